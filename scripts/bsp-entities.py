#!/usr/bin/python3
"""bsp-entities.py MAP.bsp: prints the BSP's entity lump as text (up to its first NUL),
the .map upstream q3map2's light stage reads the light entities from."""
import struct
import sys

data = open(sys.argv[1], 'rb').read()
off, length = struct.unpack_from('<ii', data, 8)
sys.stdout.write(data[off:off + length].split(b'\0')[0].decode('latin-1'))
