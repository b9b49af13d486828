// Allocator settings of the q3map2 executable, linked only when it is built
// with jemalloc (Q3L_WITH_JEMALLOC).
//
// The light stage allocates a few hundred megabytes in per-lightmap pieces
// (sample points, the float store, encoded pages) and touches every byte
// once. With 4 KiB pages the first touches cost more than a tenth of a
// -fast run in page faults on a virtual machine; jemalloc backing its
// extents with transparent huge pages removes most of them. Freed memory is
// kept rather than handed back to the kernel (no dirty or muzzy decay): each
// raw lightmap's buffers are freed and allocated again, and pages handed
// back fault and are cleared again on reuse (a tenth of an oa_minia -fast
// run was the kernel clearing pages; 1.48-1.52 s instead of 1.59-1.88 s,
// oa_thor's peak 216 MB instead of 201). One arena for every thread: the
// large per-lightmap buffers gain nothing from per-thread arenas (oa_ctf2
// -fast on 2 threads: 0.97 s against 1.01 s), and jemalloc 5.3 crashes
// creating a worker's arena when the address space is limited (ulimit -v)
// instead of failing the allocation. jemalloc reads this symbol at
// start-up; MALLOC_CONF in the environment still overrides it.
extern "C" {
// NOLINTNEXTLINE(readability-identifier-naming): the name jemalloc looks up
const char* malloc_conf = "thp:always,metadata_thp:auto,dirty_decay_ms:-1,muzzy_decay_ms:-1,narenas:1";
}
