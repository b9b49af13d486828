// Allocator settings of the q3map2 executable, linked only when it is built
// with jemalloc (Q3L_WITH_JEMALLOC).
//
// The light stage allocates a few hundred megabytes in per-lightmap pieces
// (sample points, the float store, encoded pages) and touches every byte
// once. With 4 KiB pages the first touches cost more than a tenth of a
// -fast run in page faults on a virtual machine; jemalloc backing its
// extents with transparent huge pages removes most of them. jemalloc reads
// this symbol at start-up; MALLOC_CONF in the environment still overrides it.
extern "C" {
// NOLINTNEXTLINE(readability-identifier-naming): the name jemalloc looks up
const char* malloc_conf = "thp:always,metadata_thp:auto";
}
