#include <benchmark/benchmark.h>
#include <malloc.h>

// Large blocks are otherwise mmap'd fresh and returned at every free, so each iteration on a 1M-point
// grid pays ~25k page faults (slow in this VM: ~10 us each) that dwarf the computation. Keeping freed
// memory in the heap, as a long-running viewer does, measures the algorithms instead of the kernel.
int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
