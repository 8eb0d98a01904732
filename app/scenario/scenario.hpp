// A scenario file (format v1, docs/scenario-format.md) as plain data, after parsing and validation.
// Every element keeps its source line so later checks (unknown body, impossible step)
// can still point at the file and line.
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/scenario/criterion.hpp"
#include "lag/footsteps/foot_pose.hpp"

namespace rh1 {

using Vec3 = std::array<double, 3>;

struct RampSpec {
  double x = 0, y = 0, z = 0;  // [m] start of the slope, centre line, start height
  double length = 0;           // [m] along +x
  double width = 1.6;          // [m]
  double angle_deg = 0;        // rise angle; negative goes down
  int line = 0;
};

struct StairsSpec {
  double x = 0, y = 0, z = 0;  // [m] start of the first step, centre line, base height
  int count = 0;
  double rise = 0;   // [m] per step; negative goes down
  double tread = 0;  // [m]
  double width = 1.6;
  int line = 0;
};

struct BoxSpec {
  Vec3 pos{0, 0, 0};        // [m] MuJoCo pos
  Vec3 size{0, 0, 0};       // [m] MuJoCo half-sizes
  Vec3 euler_deg{0, 0, 0};  // MuJoCo xyz Euler angles
  int line = 0;
};

struct TerrainSpec {
  std::vector<RampSpec> ramps;
  std::vector<StairsSpec> stairs;
  std::vector<BoxSpec> boxes;
  bool empty() const { return ramps.empty() && stairs.empty() && boxes.empty(); }
};

struct GaitSpec {
  double step_time = 0.8;            // [s] double + single support
  double double_support = 0.2;       // [s]
  std::optional<double> com_height;  // [m] above the support; default: the model's home COM
  double swing_height = 0.04;        // [m] apex above the higher of start and goal
  double swing_vertical = 0.0;       // of the swing, moving only vertically between levels
  double preview = 1.6;              // [s] preview horizon
  double toe_off_deg = 0;         // peak toe-down pitch of the swing foot (0: flat, as the paper)
  double toe_off_peak = 0.4;      // fraction of the swing where the toe-off pitch peaks
  double toe_off_end = 0.85;      // fraction of the swing where the foot is flat again
  double toe_off_lead = 0;        // [s] heel rise before lift-off, within the double support
  double com_height_lag = 0;      // [s] COM rises this much later, descends earlier (stairs)
  // [m] per step of the walk (repeats counted): the COM lowered around its double support
  // (lag::GaitParams::com_dip_m); written by tune, else chosen by shaping for walks out of reach
  std::vector<double> com_dips;
  // of each heel rise before lift-off, the part the ZMP reference is already on the other foot
  double zmp_transfer_early = 0;
  bool toe_off_reversed = false;  // the toe-off in reverse time (backwards down stairs)
  // toe_off_reversed="descents": reversed on the steps down only (lag::ToeOff::reversed_only_down)
  bool toe_off_reversed_down_only = false;
  // toe_off_reversed="backwards": reversed on the steps backwards only
  // (lag::ToeOff::reversed_only_backward)
  bool toe_off_reversed_backward_only = false;
  bool stance_heel_rise = false;  // reversed: the heel still rises before lift-off (forwards down)
  bool zmp_correction = true;     // Kajita's second preview stage on the multibody ZMP
  double zmp_offset_x = 0;     // [m] ZMP reference point in each foot, forward of the sole centre
  double zmp_shift_step_down = 0;  // [m] further forward under a foot whose swing steps down ahead
  double torso_lean_up = 0;    // share of an uphill slope the pelvis pitches forward (0: upright)
  double torso_lean_down = 0;  // share of a downhill slope the pelvis pitches back (0: upright)
  double torso_lean_stairs_deg = 0;  // [deg] forward pitch while the feet stand on two levels
  // <gait shaping="auto">: the planner chooses every shaping quantity not written in the file
  // (app/control/gait_shaper.hpp); "off" keeps the defaults above, the paper's fixed gait
  bool shaping_auto = true;
  std::set<std::string> given;  // the attributes the file writes out, kept exactly
  int line = 0;
};

// One entry of <walk>: the next footstep in the support foot's local axis.
struct StepSpec {
  double lx = 0;                    // [m] forward
  double ly = 0.18;                 // [m] lateral distance between the feet's centres
  std::optional<double> lz;         // [m] rise; overrides terrain following
  double yaw_deg = 0;               // heading change relative to the previous foot
  std::optional<double> roll_deg;   // landing surface roll; overrides terrain following
  std::optional<double> pitch_deg;  // landing surface pitch; overrides terrain following
  int repeat = 1;
  int line = 0;
};

enum class TerrainMode { kFlat, kFollow };

struct WalkSpec {
  TerrainMode terrain = TerrainMode::kFlat;
  lag::Side first = lag::Side::kLeft;  // the foot that swings first
  bool collision_check = true;  // the plan's swing-foot clearance check (off: to watch a strike)
  // [m] terrain following keeps each landing's ZMP point this far inside the ground's support
  double edge_clearance = 0.03;
  // [m] and keeps each landing's toe this far short of a riser ahead (0: not checked)
  double riser_clearance = 0;
  std::set<std::string> given;  // the attributes the file writes out
  std::vector<StepSpec> steps;
  int line = 0;
};

// Real-time change: replaces the named parameters of every step not yet started.
struct CommandEvent {
  double at = 0;  // [s]
  std::optional<double> lx, ly, lz, yaw_deg, roll_deg, pitch_deg;
  int line = 0;
};

// External force on a body's centre of mass, applied by the bench through xfrc_applied.
struct PushEvent {
  double at = 0;  // [s]
  std::string body;
  Vec3 force{0, 0, 0};  // [N] world frame
  double duration = 0;  // [s]
  int line = 0;
};

enum class Rule { kForbid, kAllow };

struct Criteria {
  Rule fall = Rule::kForbid;
  double min_zmp_margin = 0.0;  // [m]
  bool joint_limits_strict = true;
  double max_torque_ratio = 1.0;  // peak |tau| / nominal
  double max_final_error = 0.10;  // [m]
  Rule self_collision = Rule::kForbid;
  int line = 0;
};

struct VideoSpec {
  int width = 640, height = 480, fps = 30;
  std::string camera = "follow";
};

struct Scenario {
  std::string file;  // as given on the command line
  std::string name;
  double duration = 0;  // [s] simulated
  Expect expect = Expect::kPass;
  std::optional<Criterion> expect_reason;  // none: any failure
  std::string description;
  std::string robot_model;  // absolute or relative-to-cwd path of the MJCF
  // <robot model="..."> as written, and its line, for errors about the model (empty and 0:
  // the default model, no <robot>)
  std::string robot_model_written;
  int robot_line = 0;
  TerrainSpec terrain;
  GaitSpec gait;
  std::optional<WalkSpec> walk;  // absent: stand still
  std::vector<CommandEvent> commands;
  std::vector<PushEvent> pushes;
  Criteria criteria;
  VideoSpec video;
};

}  // namespace rh1
