// discoverage_explore_node: DisCoverage for a team of ROS 1 robots. Wiring only: maps and poses
// in, through the C++17 adapter to dc::Controller, commands out (cmd_vel or move_base goals).
// Topics, parameters and frames: docs/ros.md. Compiled as C++17 (ROS 1 message headers do not
// compile as C++20); no engine header is included here.
// Lock-step (~lock_step, direct control only): instead of a timer, every message of the sim
// node's `sim_step` topic triggers one decision, from the poses it carries, once the map updates
// it counts have arrived; each controlled robot then gets exactly one cmd_vel (docs/ros.md).
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/Twist.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "explore_adapter.hpp"
#include "name_list.hpp"

namespace {

using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

enum class Output { CmdVel, MoveBase };
enum class WhenComplete { Stop, Return, Cover };

struct Robot {
  std::string name;
  std::string base_frame;
  bool controlled = true;  // false: a team member commanded by another node
  ros::Publisher cmd_vel;
  std::unique_ptr<MoveBaseClient> move_base;
  bool has_pose = false;
  dc_ros::Pose2D pose;
  dc_ros::Pose2D start;
  bool has_start = false;
  double last_heading = 0.0;  // integrator robots (goals mode) pass the previous heading
  // Goals mode: the goal being driven to; the place the robot is being sent to (the goal, kept
  // while new goals stay within goal_update_distance of it, also once a goal ended), and when
  // the robot last came closer to that place.
  bool goal_active = false;
  double goal_x = 0.0, goal_y = 0.0;
  bool tracking = false;
  double track_x = 0.0, track_y = 0.0;
  double best_distance = 0.0;
  ros::Time last_progress;
  bool returning = false;
};

std::string joinFrame(const std::string& robot, const std::string& frame) {
  return robot.empty() ? frame : robot + "/" + frame;
}
std::string joinTopic(const std::string& robot, const std::string& topic) {
  return robot.empty() ? topic : robot + "/" + topic;
}

// nav_msgs/MapMetaData carries the resolution as float32, so 0.1 m arrives as 0.100000001490116
// m and every cell centre would move by up to 1e-8 m against the map file's grid. Map files (and
// the engine) state resolutions as decimals: take the shortest decimal whose float32 rounding is
// the received value, the map file's number whenever it has at most 7 significant digits.
double decimalResolution(float received) {
  char text[32];
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(received));
    const double decimal = std::strtod(text, nullptr);
    if (static_cast<float>(decimal) == received) return decimal;
  }
  return static_cast<double>(received);
}

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

class ExploreNode {
 public:
  ExploreNode() : pnh_("~"), listener_(tf_) {}

  bool init() {
    readParameters();
    std::string error;
    adapter_ = dc_ros::ExploreAdapter::make(config_, error);
    if (!adapter_) {
      ROS_FATAL("discoverage: %s (strategies: %s)", error.c_str(),
                dc_ros::ExploreAdapter::strategyNames().c_str());
      return false;
    }
    ROS_INFO("discoverage: %zu robot(s), strategy %s, output %s, %.2f Hz", robots_.size(),
             adapter_->describeStrategy().c_str(),
             output_ == Output::CmdVel ? "cmd_vel" : "move_base", planner_frequency_);

    map_sub_ = nh_.subscribe(map_topic_, 1, &ExploreNode::onMap, this);
    if (!updates_topic_.empty())
      updates_sub_ = nh_.subscribe(updates_topic_, 10, &ExploreNode::onMapUpdate, this);
    resume_sub_ = pnh_.subscribe("resume", 1, &ExploreNode::onResume, this);
    clear_srv_ = pnh_.advertiseService("clear_blacklist", &ExploreNode::onClearBlacklist, this);
    status_pub_ = pnh_.advertise<std_msgs::String>("status", 1, true);
    decisions_pub_ = pnh_.advertise<std_msgs::Float64MultiArray>("decisions", 10);
    if (visualize_) {
      frontier_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("frontiers", 1);
      heading_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("headings", 1);
      partition_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("partition", 1);
    }
    for (Robot& r : robots_) {
      if (!r.controlled) continue;
      if (output_ == Output::CmdVel) {
        r.cmd_vel = nh_.advertise<geometry_msgs::Twist>(joinTopic(r.name, cmd_vel_topic_), 1);
      } else {
        // No spin thread: results arrive through the global queue, on the timer's thread.
        r.move_base =
            std::make_unique<MoveBaseClient>(nh_, joinTopic(r.name, move_base_action_), false);
      }
    }
    setStatus("waiting for map");
    if (lock_step_ && output_ != Output::CmdVel) {
      ROS_WARN("discoverage: ~lock_step needs output cmd_vel; deciding on the planner timer");
      lock_step_ = false;
    }
    if (lock_step_) {
      step_sub_ = nh_.subscribe(step_topic_, 10, &ExploreNode::onStep, this);
      // Retries a step that waits for connections (a cmd_vel sent before the sim node
      // subscribed would be lost, and the sim node would wait for it forever).
      timer_ = nh_.createTimer(ros::Duration(0.05), [this](const ros::TimerEvent&) { tryStep(); });
    } else {
      timer_ =
          nh_.createTimer(ros::Duration(1.0 / planner_frequency_), &ExploreNode::onTimer, this);
    }
    return true;
  }

  void shutdown() { stopAll(); }

 private:
  template <class T>
  T param(const std::string& name, T fallback) {
    T v;
    pnh_.param<T>(name, v, fallback);
    return v;
  }

  // A list parameter, or a single string "a, b, c" as launch files pass it on the command line.
  std::vector<std::string> names(const std::string& key) {
    std::vector<std::string> out;
    if (pnh_.getParam(key, out)) return out;
    return dcros::splitNameList(param<std::string>(key, ""));
  }

  void readParameters() {
    std::vector<std::string> team = names("robots");
    if (team.empty()) team.push_back("");  // one robot, no namespace
    // One-per-robot mode: every robot runs a node for the whole team (all poses shape the
    // partition) that commands only itself.
    const std::vector<std::string> controlled = names("controlled_robots");
    const std::string base = param<std::string>("robot_base_frame", "base_link");
    for (const std::string& n : team) {
      Robot r;
      r.name = n;
      r.base_frame = joinFrame(n, base);
      r.controlled = controlled.empty() ||
                     std::find(controlled.begin(), controlled.end(), n) != controlled.end();
      robots_.push_back(std::move(r));
    }
    for (const std::string& n : controlled)
      if (std::none_of(robots_.begin(), robots_.end(), [&](const Robot& r) { return r.name == n; }))
        ROS_WARN("discoverage: controlled robot '%s' is not in ~robots", n.c_str());
    global_frame_ = param<std::string>("global_frame", "map");
    map_frame_ = global_frame_;  // until a map names its frame
    map_topic_ = param<std::string>("costmap_topic", "map");
    updates_topic_ = param<std::string>("costmap_updates_topic", "map_updates");
    planner_frequency_ = std::max(0.01, param("planner_frequency", 5.0));
    transform_tolerance_ = param("transform_tolerance", 0.3);
    progress_timeout_ = param("progress_timeout", 30.0);
    visualize_ = param("visualize", true);
    cmd_vel_topic_ = param<std::string>("cmd_vel_topic", "cmd_vel");
    move_base_action_ = param<std::string>("move_base_action", "move_base");
    const std::string output = param<std::string>("output", "cmd_vel");
    output_ = output == "move_base" ? Output::MoveBase : Output::CmdVel;
    if (output != "move_base" && output != "cmd_vel")
      ROS_WARN("discoverage: ~output '%s' is neither cmd_vel nor move_base: using cmd_vel",
               output.c_str());
    max_linear_ = param("max_linear_speed", 0.2);
    max_angular_ = param("max_angular_speed", 1.0);
    goal_tolerance_ = param("goal_update_distance", 0.5);
    return_tolerance_ = std::max(0.0, param("return_tolerance", 0.1));
    lock_step_ = param("lock_step", false);
    step_topic_ = param<std::string>("lock_step_topic", "sim_step");

    const std::string when = param<std::string>("when_complete", "stop");
    when_complete_ = when == "cover"    ? WhenComplete::Cover
                     : when == "return" ? WhenComplete::Return
                                        : WhenComplete::Stop;
    if (param("return_to_init", false)) when_complete_ = WhenComplete::Return;

    // One iteration of the engine is one planner period: per-second limits become per-iteration.
    const double period = 1.0 / planner_frequency_;
    config_.strategy = param<std::string>("strategy", "discoverage");
    XmlRpc::XmlRpcValue tunables;
    if (pnh_.getParam("strategy_parameters", tunables) &&
        tunables.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
      for (auto it = tunables.begin(); it != tunables.end(); ++it) {
        XmlRpc::XmlRpcValue& v = it->second;
        double value = v.getType() == XmlRpc::XmlRpcValue::TypeInt      ? static_cast<int>(v)
                       : v.getType() == XmlRpc::XmlRpcValue::TypeDouble ? static_cast<double>(v)
                                                                        : std::nan("");
        config_.strategy_parameters.emplace_back(it->first, value);
      }
    }
    config_.sensor_range = param("sensor_range", 2.0);
    config_.speed = max_linear_ * period;
    config_.robot_radius = param("robot_radius", 0.0);
    config_.any_angle = param<std::string>("distance_mode", "octile") == "any-angle";
    config_.unicycle = output_ == Output::CmdVel;
    config_.turn_rate = max_angular_ * period;
    config_.heading_tolerance = param("heading_tolerance", 0.2);
    config_.gain = param("gain", 0.5);
    config_.free_max = param("free_threshold", 19);
    config_.occupied_min = param("occupied_threshold", 65);
    config_.blacklist_radius = param("blacklist_radius", 0.5);
    config_.min_frontier_size = param("min_frontier_size", 0.0);
  }

  void setStatus(const std::string& s) {
    if (s == status_) return;
    status_ = s;
    std_msgs::String m;
    m.data = s;
    status_pub_.publish(m);
  }

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    const auto& q = msg->info.origin.orientation;
    const double yaw = yawOf(q);
    if (std::abs(yaw) > 1e-6) {
      // Refused, not approximated: every pose, heading and goal would be off by the rotation.
      if (!map_refused_)
        ROS_ERROR("discoverage: map refused: its origin is rotated by %.6f rad; only maps with an "
                  "unrotated origin (orientation w = 1) are supported", yaw);
      map_refused_ = true;
      stopAll();
      setStatus("map refused: rotated origin");
      return;
    }
    map_refused_ = false;
    map_frame_ = msg->header.frame_id.empty() ? global_frame_ : msg->header.frame_id;
    const dc_ros::GridInfo info{static_cast<int>(msg->info.width),
                                static_cast<int>(msg->info.height),
                                decimalResolution(msg->info.resolution),
                                msg->info.origin.position.x, msg->info.origin.position.y};
    std::string error;
    if (!adapter_->setMap(info, msg->data.data(), msg->data.size(), error))
      ROS_ERROR_THROTTLE(10, "discoverage: map rejected: %s", error.c_str());
    if (lock_step_) tryStep();
  }

  void onMapUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& msg) {
    ++updates_received_;
    applyUpdate(*msg);
    if (lock_step_) tryStep();
  }

  void applyUpdate(const map_msgs::OccupancyGridUpdate& u) {
    std::string error;
    if (!adapter_->hasMap()) return;  // the whole map comes first (latched)
    if (!adapter_->updateMap(u.x, u.y, static_cast<int>(u.width), static_cast<int>(u.height),
                             u.data.data(), u.data.size(), error))
      ROS_ERROR_THROTTLE(10, "discoverage: map update rejected: %s", error.c_str());
  }

  void onResume(const std_msgs::Bool::ConstPtr& msg) {
    paused_ = !msg->data;
    if (paused_) {
      stopAll();
      setStatus("paused");
      ROS_INFO("discoverage: paused");
    } else {
      complete_ = false;
      ROS_INFO("discoverage: resumed");
      if (lock_step_) tryStep();
    }
  }

  // Lock-step: [iteration, map updates published so far, x, y, yaw per robot of ~robots].
  void onStep(const std_msgs::Float64MultiArray::ConstPtr& msg) {
    const std::vector<double>& d = msg->data;
    if (d.size() != 2 + 3 * robots_.size()) {
      ROS_ERROR_THROTTLE(5, "discoverage: %s has %zu values, expected 2 + 3 x %zu robots",
                         step_topic_.c_str(), d.size(), robots_.size());
      return;
    }
    const long iteration = std::lround(d[0]);
    if (iteration <= decided_iteration_) return;  // the latched copy of one already answered
    step_ = {iteration, std::lround(d[1]), {}};
    for (std::size_t i = 0; i < robots_.size(); ++i)
      step_.poses.push_back({d[2 + 3 * i], d[3 + 3 * i], d[4 + 3 * i]});
    step_pending_ = true;
    tryStep();
  }

  bool connected() const {
    if (!updates_topic_.empty() && updates_sub_.getNumPublishers() == 0) return false;
    for (const Robot& r : robots_)
      if (r.controlled && r.cmd_vel.getNumSubscribers() == 0) return false;
    return true;
  }

  void tryStep() {
    if (!step_pending_ || paused_ || map_refused_ || !adapter_->hasMap()) return;
    if (updates_received_ < step_.updates) return;  // the world's latest senses are on the way
    if (!connected()) {
      ROS_INFO_THROTTLE(5, "discoverage: lock-step: waiting for the cmd_vel and map_updates "
                           "connections");
      return;
    }
    step_pending_ = false;
    decided_iteration_ = step_.iteration;
    for (std::size_t i = 0; i < robots_.size(); ++i) setPose(robots_[i], step_.poses[i]);
    if (!decideAndCommand()) {
      // The world waits for one command per robot: the answer to a failed decision is to stand.
      for (Robot& r : robots_)
        if (r.controlled) r.cmd_vel.publish(geometry_msgs::Twist());
    }
  }

  bool onClearBlacklist(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    adapter_->clearBlacklist();
    complete_ = false;
    ROS_INFO("discoverage: blacklist cleared");
    return true;
  }

  bool updatePoses() {
    const ros::Time now = ros::Time::now();
    bool all = true;
    for (Robot& r : robots_) {
      try {
        geometry_msgs::TransformStamped t =
            tf_.lookupTransform(map_frame_, r.base_frame, ros::Time(0));
        // A stale pose is worse than none: the robot would be steered from where it was.
        if (transform_tolerance_ > 0.0 && !t.header.stamp.isZero() &&
            (now - t.header.stamp).toSec() > transform_tolerance_) {
          ROS_WARN_THROTTLE(5, "discoverage: transform %s -> %s is %.2f s old (tolerance %.2f s)",
                            map_frame_.c_str(), r.base_frame.c_str(),
                            (now - t.header.stamp).toSec(), transform_tolerance_);
          all = false;
          continue;
        }
        setPose(r, {t.transform.translation.x, t.transform.translation.y,
                    yawOf(t.transform.rotation)});
      } catch (const tf2::TransformException& e) {
        ROS_WARN_THROTTLE(5, "discoverage: no pose for %s: %s", r.base_frame.c_str(), e.what());
        all = false;
      }
    }
    return all;
  }

  static void setPose(Robot& r, const dc_ros::Pose2D& pose) {
    r.pose = pose;
    if (!r.has_pose) r.last_heading = r.pose.yaw;
    r.has_pose = true;
    if (!r.has_start) {
      r.start = r.pose;
      r.has_start = true;
    }
  }

  void stopAll() {
    for (Robot& r : robots_) {
      // Lock-step: a cmd_vel is the answer to one iteration, so only decideAndCommand() sends one.
      if (r.cmd_vel && !lock_step_) r.cmd_vel.publish(geometry_msgs::Twist());
      if (r.move_base && r.goal_active) r.move_base->cancelGoal();
      r.goal_active = false;
    }
  }

  void onTimer(const ros::TimerEvent&) {
    if (paused_) return;
    if (map_refused_) return;  // ~status keeps saying why
    if (!adapter_->hasMap()) {
      setStatus("waiting for map");
      return;
    }
    if (!updatePoses()) {
      stopAll();
      setStatus("waiting for poses");
      return;
    }
    if (!decideAndCommand()) stopAll();
  }

  // One iteration from the robots' current poses; false (nothing sent) when the adapter refused.
  bool decideAndCommand() {
    std::vector<dc_ros::Pose2D> poses;
    for (const Robot& r : robots_) {
      dc_ros::Pose2D p = r.pose;
      if (output_ == Output::MoveBase) p.yaw = r.last_heading;
      poses.push_back(p);
    }
    std::string error;
    if (!adapter_->decide(poses, commands_, error)) {
      ROS_ERROR_THROTTLE(5, "discoverage: %s", error.c_str());
      return false;
    }
    const bool complete = adapter_->explorationComplete();
    if (complete && !complete_) {
      ROS_INFO("discoverage: exploration complete (no reachable frontier left)");
      if (when_complete_ == WhenComplete::Return) startReturn();
    }
    complete_ = complete;
    setStatus(complete ? "complete" : "exploring");
    const bool drive_home =
        complete && when_complete_ == WhenComplete::Return && output_ == Output::CmdVel;
    if (drive_home) {
      std::vector<std::pair<double, double>> homes;
      for (const Robot& r : robots_) homes.emplace_back(r.start.x, r.start.y);
      if (!adapter_->commandsToward(poses, homes, return_tolerance_, home_commands_, error)) {
        ROS_ERROR_THROTTLE(5, "discoverage: return: %s", error.c_str());
        home_commands_.assign(robots_.size(), dc_ros::Command{});  // idle: stand
      }
    }
    publishDecisions(poses);
    if (visualize_) publishVisualization();

    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      const dc_ros::Command& c = commands_[i];
      r.last_heading = c.heading;
      if (!r.controlled) continue;
      if (complete && when_complete_ == WhenComplete::Stop) {
        if (r.cmd_vel) r.cmd_vel.publish(geometry_msgs::Twist());
        if (r.move_base && r.goal_active) r.move_base->cancelGoal();
        r.goal_active = false;
        continue;
      }
      if (complete && when_complete_ == WhenComplete::Return) {
        // Direct control: along the geodesic path home; goals mode: the return goal went once.
        if (drive_home) driveCmdVel(r, home_commands_[i]);
        continue;
      }
      if (output_ == Output::CmdVel)
        driveCmdVel(r, c);
      else
        driveMoveBase(r, c);
    }
    return true;
  }

  void driveCmdVel(Robot& r, const dc_ros::Command& c) {
    geometry_msgs::Twist t;
    // Per iteration -> per second; the limits already bound the per-iteration values.
    if (c.turning)
      t.angular.z = std::clamp(c.turn * planner_frequency_, -max_angular_, max_angular_);
    else
      t.linear.x = std::clamp(c.forward * planner_frequency_, 0.0, max_linear_);
    r.cmd_vel.publish(t);
  }

  void sendGoal(Robot& r, double x, double y) {
    move_base_msgs::MoveBaseGoal goal;
    goal.target_pose.header.frame_id = map_frame_;
    goal.target_pose.header.stamp = ros::Time::now();
    goal.target_pose.pose.position.x = x;
    goal.target_pose.pose.position.y = y;
    goal.target_pose.pose.orientation.w = 1.0;
    Robot* robot = &r;
    r.move_base->sendGoal(goal, [this, robot](const actionlib::SimpleClientGoalState& state,
                                              const move_base_msgs::MoveBaseResultConstPtr&) {
      onGoalDone(*robot, state);
    });
    r.goal_active = true;
    r.goal_x = x;
    r.goal_y = y;
    // A goal the stack reports reached without the robot getting there (it came within the
    // stack's tolerance of a short look-ahead goal, say) is sent again and again: progress is
    // measured toward the place, not per goal, so such a place is blacklisted in the end too.
    if (r.tracking && std::hypot(x - r.track_x, y - r.track_y) < goal_tolerance_) return;
    r.tracking = true;
    r.track_x = x;
    r.track_y = y;
    r.best_distance = std::hypot(x - r.pose.x, y - r.pose.y);
    r.last_progress = ros::Time::now();
  }

  void onGoalDone(Robot& r, const actionlib::SimpleClientGoalState& state) {
    // A preempted goal was replaced by us; only an aborted (or rejected) one is a failure.
    if (state == actionlib::SimpleClientGoalState::ABORTED ||
        state == actionlib::SimpleClientGoalState::REJECTED) {
      if (r.goal_active && !r.returning) blacklist(r, "aborted");
      r.tracking = false;
    }
    if (state != actionlib::SimpleClientGoalState::PREEMPTED &&
        state != actionlib::SimpleClientGoalState::RECALLED)
      r.goal_active = false;
  }

  void blacklist(Robot& r, const char* why) {
    ROS_WARN("discoverage: %s: goal (%.2f, %.2f) %s, blacklisted", r.name.c_str(), r.goal_x,
             r.goal_y, why);
    if (!adapter_->addToBlacklist(r.goal_x, r.goal_y))
      ROS_ERROR("discoverage: %s: the goal is not a finite point", r.name.c_str());
  }

  void driveMoveBase(Robot& r, const dc_ros::Command& c) {
    if (!r.move_base->isServerConnected()) {
      ROS_WARN_THROTTLE(5, "discoverage: %s: waiting for the move_base action server",
                        r.name.c_str());
      return;
    }
    if (c.mode == dc_ros::Mode::Idle) {
      if (r.goal_active) r.move_base->cancelGoal();
      r.goal_active = false;
      r.tracking = false;
      return;
    }
    const ros::Time now = ros::Time::now();
    if (r.tracking && c.mode != dc_ros::Mode::Explore) {
      r.last_progress = now;  // a covering robot stands at its centroid: no failure
    } else if (r.tracking) {
      const double d = std::hypot(r.track_x - r.pose.x, r.track_y - r.pose.y);
      if (d < r.best_distance - 0.01) {  // [m] came closer: progress
        r.best_distance = d;
        r.last_progress = now;
      } else if ((now - r.last_progress).toSec() > progress_timeout_) {
        r.goal_x = r.track_x;
        r.goal_y = r.track_y;
        blacklist(r, "made no progress");
        if (r.goal_active) r.move_base->cancelGoal();
        r.goal_active = false;
        r.tracking = false;
        return;
      }
    }
    if (r.goal_active) {
      // Keep the running goal while the new one is near it: move_base replans on every new goal.
      if (std::hypot(c.clear_goal_x - r.goal_x, c.clear_goal_y - r.goal_y) < goal_tolerance_)
        return;
    }
    if (c.goal_distance <= 0.0) return;
    // The look-ahead point pulled back into known free space: the raw one may lie behind a wall.
    sendGoal(r, c.clear_goal_x, c.clear_goal_y);
  }

  void startReturn() {
    if (output_ == Output::CmdVel) {
      ROS_INFO("discoverage: driving every robot back to its initial pose");
      return;  // decideAndCommand() steers them home every iteration
    }
    for (Robot& r : robots_) {
      if (!r.has_start || !r.controlled) continue;
      r.returning = true;
      sendGoal(r, r.start.x, r.start.y);
    }
  }

  // [x, y, yaw, mode (0 explore, 1 cover, 2 idle), heading, goal_distance, goal_x, goal_y,
  //  linear, angular] per robot: the numbers the commands came from, for logging and tests.
  void publishDecisions(const std::vector<dc_ros::Pose2D>& poses) {
    std_msgs::Float64MultiArray m;
    m.layout.dim.resize(2);
    m.layout.dim[0].label = "robot";
    m.layout.dim[0].size = static_cast<unsigned>(poses.size());
    m.layout.dim[0].stride = static_cast<unsigned>(poses.size() * 10);
    m.layout.dim[1].label = "x,y,yaw,mode,heading,goal_distance,goal_x,goal_y,linear,angular";
    m.layout.dim[1].size = 10;
    m.layout.dim[1].stride = 10;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const dc_ros::Command& c = commands_[i];
      const double linear = c.turning ? 0.0 : c.forward * planner_frequency_;
      const double angular = c.turning ? c.turn * planner_frequency_ : 0.0;
      const double values[] = {
          poses[i].x, poses[i].y,      poses[i].yaw, static_cast<double>(c.mode),
          c.heading,  c.goal_distance, c.goal_x,     c.goal_y,
          linear,     angular};
      m.data.insert(m.data.end(), std::begin(values), std::end(values));
    }
    decisions_pub_.publish(m);
  }

  std_msgs::ColorRGBA colour(std::size_t robot, float alpha) const {
    static const float palette[][3] = {{0.12f, 0.47f, 0.71f}, {1.0f, 0.5f, 0.05f},
                                       {0.17f, 0.63f, 0.17f}, {0.58f, 0.4f, 0.74f},
                                       {0.55f, 0.34f, 0.29f}, {0.89f, 0.47f, 0.76f}};
    const float* p = palette[robot % 6];
    std_msgs::ColorRGBA c;
    c.r = p[0];
    c.g = p[1];
    c.b = p[2];
    c.a = alpha;
    return c;
  }

  // A marker in the map frame with an identity pose, added (not deleted) under `ns`/`id`.
  visualization_msgs::Marker marker(const char* ns, int id, int type, const ros::Time& stamp) const {
    visualization_msgs::Marker m;
    m.header.frame_id = map_frame_;
    m.header.stamp = stamp;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    return m;
  }

  void publishVisualization() {
    const ros::Time now = ros::Time::now();
    const dc_ros::GridInfo g = adapter_->grid();
    visualization_msgs::MarkerArray frontiers, headings;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    frontiers.markers.push_back(clear);
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      visualization_msgs::Marker m = marker("frontiers", static_cast<int>(i), visualization_msgs::Marker::POINTS, now);
      m.scale.x = m.scale.y = g.resolution;
      m.color = colour(i, 1.0f);
      for (const auto& [x, y] : adapter_->frontierCells(static_cast<int>(i))) {
        geometry_msgs::Point p;
        p.x = x;
        p.y = y;
        m.points.push_back(p);
      }
      if (!m.points.empty()) frontiers.markers.push_back(m);
    }
    const auto black = adapter_->blacklist();
    if (!black.empty()) {
      visualization_msgs::Marker m = marker("blacklist", 0, visualization_msgs::Marker::SPHERE_LIST, now);
      m.scale.x = m.scale.y = m.scale.z = 2.0 * config_.blacklist_radius;
      m.color.r = 1.0f;
      m.color.a = 0.4f;
      for (const auto& [x, y] : black) {
        geometry_msgs::Point p;
        p.x = x;
        p.y = y;
        m.points.push_back(p);
      }
      frontiers.markers.push_back(m);
    }
    frontier_pub_.publish(frontiers);

    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const dc_ros::Command& c = commands_[i];
      visualization_msgs::Marker a = marker("headings", static_cast<int>(i), visualization_msgs::Marker::ARROW, now);
      a.scale.x = 0.05;
      a.scale.y = 0.1;
      a.scale.z = 0.1;
      a.color = colour(i, 1.0f);
      geometry_msgs::Point from, to;
      from.x = robots_[i].pose.x;
      from.y = robots_[i].pose.y;
      to.x = c.goal_x;
      to.y = c.goal_y;
      if (c.goal_distance <= 0.0) {  // an arrow of the sensor range's length along the heading
        to.x = from.x + 0.5 * std::cos(c.heading);
        to.y = from.y + 0.5 * std::sin(c.heading);
      }
      a.points = {from, to};
      headings.markers.push_back(a);
    }
    heading_pub_.publish(headings);

    nav_msgs::OccupancyGrid part;
    part.header.frame_id = map_frame_;
    part.header.stamp = now;
    part.info.resolution = static_cast<float>(g.resolution);
    part.info.width = static_cast<unsigned>(g.width);
    part.info.height = static_cast<unsigned>(g.height);
    part.info.origin.position.x = g.origin_x;
    part.info.origin.position.y = g.origin_y;
    part.info.origin.orientation.w = 1.0;
    const std::vector<std::int32_t> owners = adapter_->owners();
    part.data.resize(owners.size());
    for (std::size_t i = 0; i < owners.size(); ++i)
      part.data[i] = static_cast<std::int8_t>(owners[i] < 0 ? -1 : std::min(owners[i], 100));
    partition_pub_.publish(part);
  }

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener listener_;
  std::unique_ptr<dc_ros::ExploreAdapter> adapter_;
  dc_ros::AdapterConfig config_;
  std::vector<Robot> robots_;
  std::vector<dc_ros::Command> commands_;
  std::vector<dc_ros::Command> home_commands_;  // return_to_init under direct control
  std::string global_frame_, map_frame_ = "map", map_topic_, updates_topic_;
  std::string cmd_vel_topic_, move_base_action_;
  Output output_ = Output::CmdVel;
  WhenComplete when_complete_ = WhenComplete::Stop;
  double planner_frequency_ = 5.0, transform_tolerance_ = 0.3, progress_timeout_ = 30.0;
  double max_linear_ = 0.2, max_angular_ = 1.0, goal_tolerance_ = 0.5, return_tolerance_ = 0.1;
  bool visualize_ = true, paused_ = false, complete_ = false;
  bool map_refused_ = false;  // the latest whole map had a rotated origin
  // Lock-step: the announced iteration waiting for its map updates and connections.
  struct Step {
    long iteration = -1;
    long updates = 0;  // map updates the world had published when it announced the iteration
    std::vector<dc_ros::Pose2D> poses;
  };
  bool lock_step_ = false, step_pending_ = false;
  std::string step_topic_;
  Step step_;
  long decided_iteration_ = -1, updates_received_ = 0;
  std::string status_;
  ros::Subscriber map_sub_, updates_sub_, resume_sub_, step_sub_;
  ros::ServiceServer clear_srv_;
  ros::Publisher status_pub_, decisions_pub_, frontier_pub_, heading_pub_, partition_pub_;
  ros::Timer timer_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "discoverage_explore");
  ExploreNode node;
  if (!node.init()) return 1;
  ros::spin();
  node.shutdown();
  return 0;
}
