// The robot's sensor/actuator contract (DESIGN.md §2): plain structs that cross the
// agent/simulator firewall. Header-only, no dependencies beyond the standard library.
//
// Frames: B = robot base frame (x towards the table, z up, metres); F = flange
// (tool0); C = camera optical frame (OpenCV: +z forward, +x right, +y down).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace irl::io {

inline constexpr int kArmDof = 6;
using JointVector = std::array<double, kArmDof>;  // radians, order shoulder_pan..wrist_3

// Pinhole intrinsics in pixels; no distortion. Principal point at the image centre.
struct Intrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
};

// One camera frame. rgb: row-major, row 0 at the top, 3 bytes per pixel.
// depth: metres along the optical axis (z in C), row 0 at the top; 0 = no return.
struct RgbdFrame {
  std::string camera;  // "wrist" or "scene"
  Intrinsics intrinsics;
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
  bool valid() const {
    const auto n = static_cast<std::size_t>(intrinsics.width) * intrinsics.height;
    return n > 0 && rgb.size() == 3 * n && depth.size() == n;
  }
};

struct JointState {
  JointVector position{};  // rad
  JointVector velocity{};  // rad/s
  double gripper_width_m = 0.0;  // distance between the finger pads, 0 .. 0.085 m
};

struct Observation {
  double time_s = 0.0;  // simulated time
  std::int64_t tick = 0;
  JointState joints;
  RgbdFrame wrist;  // empty (invalid) when the scenario disables rendering of that camera
  RgbdFrame scene;
};

// Operator speech as the agent hears it (synthetic STT), and agent speech out.
//
// Robot speech carries its dialogue act, as a robot's dialogue manager would show it on the
// cell's screen next to the spoken text: "say" (plain statement), "ask" (a question; then
// `question` is its impasse type and `about` what it asks about), "greet" (the robot has
// identified the person in front of it), "explain" (an answer to why / what / how), "done"
// (a request is finished: achieved or abandoned, `about` says which). Operator speech
// leaves act, question and about empty: the agent has only the text.
struct Speech {
  std::string speaker;  // "operator:<id>" or "robot"
  std::string text;
  double confidence = 1.0;  // STT confidence in [0, 1]
  double time_s = 0.0;
  std::string act;       // robot speech: say | ask | greet | explain | done
  std::string question;  // robot questions: the impasse type (see agent/cognition/impasse.h)
  std::string about;     // robot questions and done: the symbol concerned, e.g. "screwdriver"
};

// A keyboard entry typed by the operator at the cell's terminal (thesis table 6.4, step 8:
// name and dominant hand of a new person). Exact text, no STT noise.
struct KeyboardEntry {
  std::string field;  // "name" or "dominant_hand"
  std::string value;
  double time_s = 0.0;
};

// A grasp g = (x, y, z, theta) in B: tool-centre point position (m) and the rotation of the
// jaw-closing direction about B's z axis (rad). Top-down: the tool z axis points down.
struct Grasp {
  double x = 0.0, y = 0.0, z = 0.0, theta = 0.0;
};

// What the scripted-grasp agent (agent/agent.h) is told to do in a smoke scenario: the
// scenario gives the grasp of a named part directly, where the interactive agent learns it
// as an affordance from demonstrations.
struct Instruction {
  std::string verb;    // e.g. "pickup"
  std::string object;  // the object's word
  bool has_grasp = false;
  Grasp grasp;  // in B, valid when has_grasp
};

// What the agent hears this tick.
struct Heard {
  std::vector<Speech> speech;
  std::vector<Instruction> instructions;
  std::vector<KeyboardEntry> keyboard;
};

// Hand-over convention shared by the robot and the people of the cell: an object is handed
// over with the tool-centre point this far above the centre of the receiving hand (m).
inline constexpr double kHandoverAboveHandM = 0.08;

struct ArmCommand {
  JointVector position{};         // target joint positions, rad
  double gripper_closing = 0.0;   // 0 = fully open (85 mm), 1 = fully closed
};

// The agent's own account of a grasp it executed, from its own sensing only.
struct GraspReport {
  Grasp grasp;                    // the grasp it executed, in B
  bool sensed_success = false;    // gripper width after the lift says something is held
  double sensed_width_m = 0.0;    // gripper width after the lift
  double time_s = 0.0;
};

// An act-or-ask decision on a grasp: the risk tau the agent's trust method gave the
// grasp its affordance network chose, and what it did (ask iff tau >= threshold). The
// testbench labels every decision counterfactually (runner/episode/grasp_trial.h); the agent never
// sees the labels.
struct GraspDecision {
  int index = 0;           // 0-based, in the episode
  std::string object;      // the object's word
  std::string human;       // whose preference ("human_1")
  std::string method;      // the trust method ("trustnet", ...)
  double tau = 0.0;        // in [0, 1], higher = riskier
  double threshold = 0.0;  // tau_thresh in force
  bool ask = false;
  bool has_grasp = true;   // false: the network found no grasp pixel (tau = 1)
  Grasp grasp;             // the grasp in B it would execute (m, rad)
};

// The agent's own account of a grasp lesson it closed (the person's "yes" after their
// demonstration): it trained an affordance network on it (a new one, or refined), or it reuses
// the network of a known person whose preference the demonstration agrees with.
struct LessonReport {
  std::string human;        // whose preference ("human_3")
  std::string object;       // the object's word
  bool trained = false;     // an affordance network was trained on the lesson
  std::string reused_from;  // the person whose network it reuses ("human_1"); empty if none
  double time_s = 0.0;
};

// The cameras the agent will read on the next tick (DESIGN.md §1: world.Sense(out.look)). A
// camera it does not ask for is not rendered: that tick's observation has no frame of it
// (an invalid RgbdFrame), exactly as on a tick between two frames of the camera's rate.
struct Look {
  bool wrist = true;
  bool scene = true;
};

struct AgentOutput {
  ArmCommand command;
  Look look;  // what the agent will look at next; by default every camera
  std::vector<Speech> speech;
  std::vector<GraspReport> grasp_reports;  // grasps finished this tick
  std::vector<GraspDecision> decisions;    // act-or-ask decisions made this tick
  std::vector<LessonReport> lessons;       // grasp lessons closed this tick
  std::string phase;                       // human-readable phase, for the recording
  // The agent's trace for the recording timeline: one JSON object per entry (behaviour-tree
  // status changes, memory writes, learning events). Not read by operators or metrics.
  std::vector<std::string> trace;
  bool done = false;  // the agent has finished its task (or given up)
};

}  // namespace irl::io
