// Runs a scenario of scenarios/dialogue/ end to end, without a recording (the dialogue scenario
// tests of tests/runner/episode/).
#pragma once

#include <string>

#include "runner/episode/episode.h"
#include "runner/input/scenario.h"
#include "tests/support/build_paths.h"

namespace irl::test_support {

inline runner::EpisodeOutput RunDialogue(const std::string& file) {
  const runner::Scenario sc = runner::ReadScenario(SourceDir() + "/scenarios/dialogue/" + file, AssetsDir());
  runner::RunOptions opt;
  opt.assets_dir = AssetsDir();
  opt.record = false;
  return runner::RunEpisode(sc, opt);
}

}  // namespace irl::test_support
