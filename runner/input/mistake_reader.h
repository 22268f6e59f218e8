// The scripted errors of an interaction scenario's people and their repairs (docs/scenarios.md,
// "Mistakes and repair"): the keys "mistake" and "corrects" of a `say` step and the `stop` step,
// read into operators::ScriptStep. Throws InputError naming the file, the key path and what was
// expected.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "operators/interaction_spec.h"
#include "runner/input/json_reader.h"
#include "sim/world_spec.h"

namespace irl::runner {

// s: the script step's reader; st: the step as read so far (its kind and meaning); earlier: the
// steps before it; ops: the operators; words: object id -> word.
void ReadScriptMistakes(const JsonReader& s, const std::vector<sim::ObjectInstance>& objects,
                        const std::map<std::string, std::string>& words,
                        const std::vector<operators::OperatorSpec>& ops,
                        const std::vector<operators::ScriptStep>& earlier, operators::ScriptStep* st);

}  // namespace irl::runner
