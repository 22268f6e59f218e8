#include "runner/input/mistake_reader.h"

#include <algorithm>
#include <cctype>

#include "runner/input/object_library.h"

namespace irl::runner {
namespace {

using operators::ScriptStep;

const NumberRange kStopSpeedRange{0.0, 3.2, true, false};  // rad/s: above 0, at most the fastest joint's limit
const NumberRange kLiftRange{0.0, 0.3, true, false};       // m: above 0, at most 0.3 (the carry is 0.2 higher)

const sim::ObjectInstance* ObjectCalled(const std::vector<sim::ObjectInstance>& objects,
                                        const std::map<std::string, std::string>& words, const std::string& word) {
  for (const sim::ObjectInstance& o : objects) {
    const auto it = words.find(o.id);
    if ((it != words.end() ? it->second : o.model.model) == word) return &o;
  }
  return nullptr;
}

std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> out;
  std::string w;
  for (char c : text + " ") {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!w.empty()) {
      out.push_back(w);
      w.clear();
    }
  }
  return out;
}

}  // namespace

void ReadScriptMistakes(const JsonReader& s, const std::vector<sim::ObjectInstance>& objects,
                        const std::map<std::string, std::string>& words,
                        const std::vector<operators::OperatorSpec>& ops, const std::vector<ScriptStep>& earlier,
                        ScriptStep* st) {
  std::vector<std::string> object_words;
  for (const sim::ObjectInstance& o : objects) {
    const auto it = words.find(o.id);
    object_words.push_back(it != words.end() ? it->second : o.model.model);
  }
  const bool request = st->kind == ScriptStep::Kind::kSay && !st->asks_explanation && !s.Has("corrects") &&
                       !s.Has("you_are_wrong");
  if (const auto a = s.Find("stop_at_rad_s")) {
    if (st->kind != ScriptStep::Kind::kStop) a->Fail("only a `stop` step has `stop_at_rad_s`");
    st->stop_at_rad_s = a->Number(kStopSpeedRange);
  }
  if (st->kind == ScriptStep::Kind::kStop) {
    if (!st->concurrent) s.At("stop").Fail("\"stop\" is said while the robot works on a request: make the step `concurrent`");
    const ScriptStep& before = earlier.back();  // concurrent steps are never first
    if (before.kind != ScriptStep::Kind::kSay || before.asks_explanation || !before.corrects.empty()) {
      s.At("stop").Fail("a `stop` step follows the request it interrupts (a `say` step that is a request)");
    }
  }
  if (const auto m = s.Find("mistake")) {
    if (!request) m->Fail("only a `say` step that is a request has a `mistake`");
    m->ExpectObject({"wrong_part", "wrong_word"});
    if (m->Has("wrong_part") == m->Has("wrong_word")) m->Fail("a mistake has exactly one of `wrong_part`, `wrong_word`");
    if (st->objects.empty()) m->Fail("the request has no object to err about");
    const sim::ObjectInstance* meant = ObjectCalled(objects, words, st->objects[0]);
    if (const auto wp = m->Find("wrong_part")) {
      st->wrong_part = wp->NonEmptyString();
      const std::vector<std::string> parts = PartNames(meant->model);
      if (std::find(parts.begin(), parts.end(), st->wrong_part) == parts.end()) {
        wp->Fail("model `" + meant->model.model + "` (the `" + st->objects[0] + "` of this request) has no part `" +
                 st->wrong_part + "`;" + DidYouMean(st->wrong_part, parts) + " its parts are " + JoinQuoted(parts));
      }
      for (const operators::OperatorSpec& op : ops) {
        if (op.id != st->operator_id) continue;
        const auto pref = op.preferences.find(meant->model.model);
        if (pref == op.preferences.end() || pref->second.authorised.empty()) {
          wp->Fail("operator `" + op.id + "` has no preference for `" + meant->model.model +
                   "`: no grasp of it is demonstrated, so none can be wrong");
        }
        const auto& auth = pref->second.authorised;
        if (std::find(auth.begin(), auth.end(), st->wrong_part) != auth.end()) {
          wp->Fail("`" + st->wrong_part + "` is a part operator `" + op.id +
                   "` authorises: showing it is no mistake; expected another part of " + JoinQuoted(parts));
        }
      }
    }
    if (const auto ww = m->Find("wrong_word")) {
      st->wrong_word = ww->NonEmptyString();
      if (std::find(object_words.begin(), object_words.end(), st->wrong_word) == object_words.end()) {
        ww->Fail("no object is called `" + st->wrong_word + "`;" + DidYouMean(st->wrong_word, object_words) +
                 " words: " + JoinQuoted(object_words));
      }
      if (st->wrong_word == st->objects[0]) {
        ww->Fail("`" + st->wrong_word + "` is the word of the object meant (request.objects[0]): no mistake");
      }
      const std::vector<std::string> said = Words(st->text);
      if (std::find(said.begin(), said.end(), st->wrong_word) == said.end()) {
        ww->Fail("the person calls the `" + st->objects[0] + "` `" + st->wrong_word + "`, so `say` must hold `" +
                 st->wrong_word + "`; found \"" + st->text + "\"");
      }
      for (const ScriptStep& e : earlier) {
        if (e.operator_id == st->operator_id && !e.wrong_word.empty() && (e.wrong_word == st->wrong_word)) {
          bool corrected = false;
          for (const ScriptStep& c : earlier) corrected = corrected || c.corrects == st->wrong_word;
          if (!corrected) ww->Fail("`" + st->wrong_word + "` is already a wrong word of operator `" + st->operator_id + "`, not corrected yet");
        }
      }
    }
  }
  if (s.Has("once_lifted_m") && !s.Has("you_are_wrong")) s.At("once_lifted_m").Fail("only a `you_are_wrong` step has `once_lifted_m`");
  if (const auto w = s.Find("you_are_wrong")) {
    if (!w->Bool()) w->Fail("expected true");
    if (st->kind != ScriptStep::Kind::kSay) w->Fail("only a `say` step has `you_are_wrong`");
    if (s.Has("request") || s.Has("mistake") || s.Has("points_at") || s.Has("case") || s.Has("corrects")) {
      w->Fail("\"you are wrong\" is not a request: no `request`, `mistake`, `points_at`, `case` or `corrects` beside it");
    }
    bool taught = false;
    for (const ScriptStep& e : earlier) {
      taught = taught || (e.operator_id == st->operator_id && e.kind == ScriptStep::Kind::kSay && !e.objects.empty());
    }
    if (!taught) w->Fail("no earlier request of operator `" + st->operator_id + "` taught the robot a lesson to reject");
    if (st->concurrent) {  // said during the grasp of the request it follows
      const ScriptStep& before = earlier.back();
      if (before.kind != ScriptStep::Kind::kSay || before.asks_explanation || before.objects.empty() ||
          !before.corrects.empty() || before.you_are_wrong || before.operator_id != st->operator_id) {
        w->Fail("a `concurrent` \"you are wrong\" is said during the grasp of the request it follows: the step "
                "before must be a request of operator `" + st->operator_id + "` with an object");
      }
    }
    if (const auto h = s.Find("once_lifted_m")) {
      if (!st->concurrent) h->Fail("only a `concurrent` \"you are wrong\" (said during a grasp) waits until the object is lifted");
      st->once_lifted_m = h->Number(kLiftRange);
    }
    const std::vector<std::string> said = Words(st->text);
    if (std::find(said.begin(), said.end(), "wrong") == said.end() || std::find(said.begin(), said.end(), "you") == said.end()) {
      w->Fail("the person says \"you are wrong\"; found \"" + st->text + "\"");
    }
    st->you_are_wrong = true;
  }
  if (s.Has("corrects")) {
    const JsonReader c = s.At("corrects");
    if (st->kind != ScriptStep::Kind::kSay) c.Fail("only a `say` step has `corrects`");
    if (s.Has("request") || s.Has("mistake") || s.Has("points_at") || s.Has("case")) {
      c.Fail("a correction is not a request: no `request`, `mistake`, `points_at` or `case` beside it");
    }
    st->corrects = c.NonEmptyString();
    const ScriptStep* mistake = nullptr;
    for (const ScriptStep& e : earlier) {
      if (e.operator_id == st->operator_id && e.wrong_word == st->corrects) mistake = &e;
      if (e.operator_id == st->operator_id && e.corrects == st->corrects) mistake = nullptr;
    }
    if (!mistake) {
      c.Fail("no earlier step of operator `" + st->operator_id + "` has the uncorrected mistake {\"wrong_word\": \"" +
             st->corrects + "\"}");
    }
    st->corrected_to = mistake->objects[0];
    const std::vector<std::string> said = Words(st->text);
    if (std::find(said.begin(), said.end(), "not") == said.end() ||
        std::find(said.begin(), said.end(), st->corrects) == said.end()) {
      c.Fail("a correction says \"not the " + st->corrects + "\" (e.g. \"that is not the " + st->corrects +
             ", it is the " + st->corrected_to + "\"); found \"" + st->text + "\"");
    }
  }
}

}  // namespace irl::runner
