// The kernel pinning of agent/learning/cpu_kernels.h, through tests/agent/learning/kernels_probe.cc
// run in child processes with different environments:
// - pinned, the network does not depend on what the environment asks for (the pin is set
//   before libtorch reads it), so it is the one any machine of this kind trains;
// - unpinned, asking for other kernels (those of a CPU without AVX2) trains another network:
//   the kernels matter, so the pin is not a no-op.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include "agent/learning/cpu_kernels.h"
#include "tests/support/build_paths.h"

namespace irl::agent::learning {
namespace {

std::string Probe(const std::string& env) {
  const std::string cmd = "env " + env + " " + irl::test_support::KernelsProbeBin() + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 256> buf{};
  while (p && fgets(buf.data(), buf.size(), p.get()) != nullptr) out += buf.data();
  return out;
}

std::string WeightsOf(const std::string& probe_output) {
  const auto at = probe_output.find("weights ");
  return at == std::string::npos ? "(none: " + probe_output + ")" : probe_output.substr(at + 8, 16);
}

TEST(CpuKernels, PinnedNetworkIgnoresTheEnvironmentUnpinnedKernelsChangeIt) {
  const CpuKernelInfo k = DescribeCpuKernels();
  ASSERT_TRUE(k.pinned) << "IRL_NATIVE_CPU_KERNELS=1 is set for this test process";
  EXPECT_FALSE(k.cpu_model.empty());
  EXPECT_NE(k.blas_library.find("blas"), std::string::npos) << k.blas_library;

  const std::string pinned = Probe("-u IRL_NATIVE_CPU_KERNELS");
  ASSERT_NE(pinned.find("pinned 1"), std::string::npos) << pinned;
  EXPECT_NE(pinned.find("aten " + k.aten_capability), std::string::npos) << pinned;
  const std::string asked = Probe("-u IRL_NATIVE_CPU_KERNELS ATEN_CPU_CAPABILITY=default DNNL_MAX_CPU_ISA=SSE41");
  EXPECT_EQ(WeightsOf(pinned), WeightsOf(asked)) << "the pin did not hold:\n" << pinned << asked;
  if (k.aten_capability != "avx2") GTEST_SKIP() << "this CPU has no AVX2: no other kernels to compare with";
  const std::string other = Probe("IRL_NATIVE_CPU_KERNELS=1 ATEN_CPU_CAPABILITY=default DNNL_MAX_CPU_ISA=SSE41");
  EXPECT_NE(WeightsOf(pinned), WeightsOf(other)) << "scalar kernels trained the same network:\n" << pinned << other;
}

}  // namespace
}  // namespace irl::agent::learning
