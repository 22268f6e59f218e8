#include "reports/html/mistakes_section.h"

#include "reports/html/page.h"
#include "reports/html/table.h"

namespace irl::reports::html {

std::string MistakesSection(const Json& result) {
  const Json& metrics = At(result, "metrics");
  if (!Number(At(metrics, "mistakes_injected"))) return "";
  Table summary("mistakes-summary", {"mistakes injected", "repaired", "wrong knowledge at the end",
                                     "longest stop to rest (s)"});
  summary.OneLine().Add(Row()
                            .TdValue(At(metrics, "mistakes_injected"))
                            .TdValue(At(metrics, "mistakes_repaired"))
                            .TdValue(At(metrics, "wrong_knowledge_at_end"), false)
                            .TdValue(At(metrics, "stop_halt_max_s")));
  Table table("mistakes", {"kind", "script step", "operator", "object meant", "detail", "made (s)", "repaired",
                           "wrong knowledge at the end", "evidence"});
  table.WhenEmpty("The script holds mistakes, but no person made one (their occasion never came).");
  const Json& mistakes = At(result, "mistakes");
  if (mistakes.is_array()) {
    for (const Json& m : mistakes) {
      std::string evidence;
      if (Str(At(m, "kind")) == "stop") {
        evidence = "at rest " + Text(At(m, "halt_s")) + " s after \"stop\"; request achieved: " + Text(At(m, "request_achieved"));
      } else if (Str(At(m, "kind")) == "wrong_part") {
        evidence = Text(At(m, "grasps_after_right")) + " of " + Text(At(m, "grasps_after")) +
                   " later grasps in the authorised area, off the wrong part";
      } else {
        evidence = "corrected at " + Text(At(m, "corrected_s")) + " s; " + Text(At(m, "requests_after_right")) + " of " +
                   Text(At(m, "requests_after")) + " later requests handed the object meant";
      }
      const bool ok = IsTrue(At(m, "repaired")) && !IsTrue(At(m, "wrong_knowledge_at_end"));
      table.Add(Row(ok ? "" : "fail")
                    .Td(Str(At(m, "kind")))
                    .TdValue(At(m, "step"))
                    .Td(Str(At(m, "operator")))
                    .Td(Str(At(m, "object")))
                    .Td(Str(At(m, "detail")))
                    .TdValue(At(m, "made_s"))
                    .TdValue(At(m, "repaired"), true)
                    .TdValue(At(m, "wrong_knowledge_at_end"), false)
                    .Td(evidence));
    }
  }
  return SectionOpen("s-mistakes", "Mistakes and repair") + summary.Html() + "\n" + table.Html() +
         "\n<p class=\"muted\">Judged by the testbench from the world and the robot's behaviour (the arm's joint "
         "speeds, the grasps' contacts, the objects handed over), never from the agent's memories or trace.</p>\n"
         "</section>\n";
}

}  // namespace irl::reports::html
