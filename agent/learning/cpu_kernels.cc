#include "agent/learning/cpu_kernels.h"

#include <link.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

namespace irl::agent::learning {

namespace {

bool CpuHasAvx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

bool NativeRequested() {
  const char* v = std::getenv("IRL_NATIVE_CPU_KERNELS");
  return v != nullptr && std::strcmp(v, "1") == 0;
}

std::once_flag pin_once;
bool pinned = false;

void PinNow() {
  if (NativeRequested()) return;
  const bool avx2 = CpuHasAvx2();
  setenv("ATEN_CPU_CAPABILITY", avx2 ? "avx2" : "default", /*overwrite=*/1);
  setenv("DNNL_MAX_CPU_ISA", avx2 ? "AVX2" : "SSE41", 1);
  setenv("ONEDNN_MAX_CPU_ISA", avx2 ? "AVX2" : "SSE41", 1);
  pinned = true;
}

// Before main: nothing of libtorch has run yet.
const bool kPinnedAtStart = [] {
  PinCpuKernels();
  return true;
}();

int FindBlas(struct dl_phdr_info* info, size_t, void* data) {
  const char* name = info->dlpi_name;
  if (name != nullptr && std::strstr(name, "blas") != nullptr) {
    auto* out = static_cast<std::string*>(data);
    if (out->empty()) *out = name;
  }
  return 0;
}

}  // namespace

void PinCpuKernels() { std::call_once(pin_once, PinNow); }

CpuKernelInfo DescribeCpuKernels() {
  PinCpuKernels();
  CpuKernelInfo info;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      info.cpu_model = colon == std::string::npos ? line : line.substr(colon + 2);
      break;
    }
  }
  const char* aten = std::getenv("ATEN_CPU_CAPABILITY");
  const char* isa = std::getenv("DNNL_MAX_CPU_ISA");
  info.aten_capability = pinned && aten != nullptr ? aten : "";
  info.dnnl_max_isa = pinned && isa != nullptr ? isa : "";
  dl_iterate_phdr(FindBlas, &info.blas_library);
  char resolved[4096];
  if (!info.blas_library.empty() && realpath(info.blas_library.c_str(), resolved) != nullptr) {
    info.blas_library = resolved;
  }
  info.pinned = pinned;
  (void)kPinnedAtStart;
  return info;
}

}  // namespace irl::agent::learning
