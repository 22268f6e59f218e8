// The CPU kernels libtorch may use, pinned so that a network trained from the same data and
// seed has the same weights on every x86-64 machine of this project's kind (DESIGN.md §3).
//
// libtorch picks its kernels by the CPU's instruction set: ATen's vectorised kernels by
// ATEN_CPU_CAPABILITY (default / avx2 / avx512), oneDNN's convolutions by DNNL_MAX_CPU_ISA.
// A Xeon with AVX-512 and an EPYC without it would then round differently and train different
// networks. PinCpuKernels caps both at AVX2 (every machine of this kind has it; a CPU without
// AVX2 gets the scalar kernels, and DescribeCpuKernels says so). The BLAS behind libtorch's
// linear layers is the system's libblas.so.3 (Debian's reference BLAS unless another
// implementation is installed as the alternative): it cannot be pinned from inside the process,
// so DescribeCpuKernels names it.
//
// IRL_NATIVE_CPU_KERNELS=1 in the environment leaves libtorch's own choice (for speed
// experiments only: results then depend on the machine).
#pragma once

#include <string>

namespace irl::agent::learning {

// Sets ATEN_CPU_CAPABILITY and DNNL_MAX_CPU_ISA (overriding values already in the environment)
// once per process. Both are read by libtorch at its first operation: this runs before main
// (a static initialiser of this file) and again, harmlessly, before every training.
void PinCpuKernels();

struct CpuKernelInfo {
  std::string cpu_model;        // /proc/cpuinfo "model name"
  std::string aten_capability;  // the capability ATen is pinned to, "avx2" or "default" ("" when not pinned)
  std::string dnnl_max_isa;     // the cap given to oneDNN, "AVX2" or "SSE41" ("" when not pinned)
  std::string blas_library;     // the file behind libblas.so.3 in this process
  bool pinned = false;
};

// What this process is pinned to (libtorch does not export what it chose: the test
// tests/agent/learning/cpu_kernels_test.cc shows that it follows the pin).
CpuKernelInfo DescribeCpuKernels();

}  // namespace irl::agent::learning
