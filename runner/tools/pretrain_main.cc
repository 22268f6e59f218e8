// irl_pretrain_encoder: pretrains the affordance network's encoder on procedurally generated
// shapes (synthetic_shapes.h, never the object library) and writes its weights (a torch
// archive). Deterministic: the same options give the same bytes (scripts/pretrain_encoder.sh).
//
//   irl_pretrain_encoder --out assets/learning/encoder.pt [--shapes N] [--epochs E] [--seed S]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "agent/learning/affordance_learner.h"

int main(int argc, char** argv) {
  using irl::agent::learning::PretrainOptions;
  PretrainOptions options;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "irl_pretrain_encoder: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    try {
      if (a == "--out") out = value();
      else if (a == "--shapes") options.shapes = std::stoi(value());
      else if (a == "--epochs") options.epochs = std::stoi(value());
      else if (a == "--seed") options.seed = std::stoull(value());
      else {
        std::cerr << "usage: irl_pretrain_encoder --out FILE [--shapes N] [--epochs E] [--seed S]\n";
        return 2;
      }
    } catch (const std::exception&) {
      std::cerr << "irl_pretrain_encoder: bad value for " << a << "\n";
      return 2;
    }
  }
  if (out.empty() || options.shapes <= 0 || options.epochs <= 0) {
    std::cerr << "usage: irl_pretrain_encoder --out FILE [--shapes N>0] [--epochs E>0] [--seed S]\n";
    return 2;
  }
  irl::agent::learning::PretrainReport report;
  const auto t0 = std::chrono::steady_clock::now();  // a tool's own wall time, printed only
  const std::string bytes = irl::agent::learning::PretrainEncoder(options, &report);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string tmp = out + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) {
      std::cerr << "irl_pretrain_encoder: cannot write " << tmp << "\n";
      return 1;
    }
  }
  std::filesystem::rename(tmp, out);
  std::printf("encoder: %s, %zu bytes; %d synthetic shapes x %d epochs, loss %.4f -> %.4f, %.1f s\n", out.c_str(),
              bytes.size(), options.shapes, options.epochs, report.first_epoch_loss, report.last_epoch_loss,
              wall_s);
  return 0;
}
