// discoverage_sim_node: the project's simulator behind the interface of a real team, so the whole
// loop runs on one machine without Gazebo or Stage. Ground truth from a map file; robots driven by
// <robot>/cmd_vel; the team's shared map published as a latched `map` plus `map_updates` windows;
// poses on tf (global_frame -> <robot>/base_link). Wiring only: the world is sim_world.hpp.
// Goals: a minimal move_base action server per robot that drives it along the geodesic path
// through known free space (dc::routeLeg behind sim_world.hpp), as a navigation stand-in.
// Lock-step mode (~lock_step): the world advances one step only after a cmd_vel of every robot
// answered the latched `sim_step` message of the current iteration (docs/ros.md).
// C++17, like the explore node (ROS 1 message headers do not compile as C++20).
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>
#include <tf2_ros/transform_broadcaster.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "name_list.hpp"
#include "sim_world.hpp"

namespace {

using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

// One robot's move_base stand-in: the goal it drives to, if any.
struct GoalServer {
  std::unique_ptr<MoveBaseServer> server;
  bool active = false;
  double x = 0.0, y = 0.0;  // [m], map frame
  bool abort_next = false;  // a simulated navigation failure for the next goal
};

struct Command {
  double linear = 0.0;   // [m/s]
  double angular = 0.0;  // [rad/s]
  ros::Time stamp;
  bool fresh = false;  // lock-step: arrived since the current iteration was announced
};


// "x,y,yaw; x,y,yaw; ..." [m, m, rad]
bool parseStarts(const std::string& text, std::vector<dc_ros::Pose2D>& out) {
  std::stringstream all(text);
  std::string one;
  while (std::getline(all, one, ';')) {
    if (one.find_first_not_of(" \t") == std::string::npos) continue;
    std::stringstream s(one);
    dc_ros::Pose2D p;
    char c1 = 0, c2 = 0;
    if (!(s >> p.x >> c1 >> p.y)) return false;
    if (s >> c2 >> p.yaw) {
      if (c2 != ',') return false;
    } else {
      p.yaw = 0.0;
    }
    if (c1 != ',') return false;
    out.push_back(p);
  }
  return !out.empty();
}

class SimNode {
 public:
  SimNode() : pnh_("~") {}

  bool init() {
    std::string map_file, starts_text, robots_text;
    pnh_.param<std::string>("map_file", map_file, "");
    pnh_.param<std::string>("starts", starts_text, "");
    pnh_.param<std::string>("robots", robots_text, "");
    pnh_.param("sensor_range", config_.sensor_range, 2.0);
    pnh_.param("rate", rate_, 10.0);
    pnh_.param("map_publish_period", map_period_, 2.0);
    pnh_.param("cmd_timeout", cmd_timeout_, 0.5);
    pnh_.param<std::string>("global_frame", frame_, "map");
    pnh_.param<std::string>("robot_base_frame", base_frame_, "base_link");
    pnh_.param("known_space_motion", config_.known_space_motion, true);
    pnh_.param("lock_step", lock_step_, false);
    pnh_.param<std::string>("lock_step_topic", step_topic_, "sim_step");
    pnh_.param("max_iterations", max_iterations_, 0);
    pnh_.param("move_base", offer_move_base_, true);
    pnh_.param("goal_speed", goal_speed_, 0.5);
    pnh_.param("goal_tolerance", goal_tolerance_, 0.02);
    std::string abort_text;
    pnh_.param<std::string>("abort_first_goal", abort_text, "");
    const std::vector<std::string> abort_first = dcros::splitNameList(abort_text);
    config_.map_path = map_file;
    names_ = dcros::splitNameList(robots_text);
    if (!parseStarts(starts_text, config_.starts)) {
      ROS_FATAL("discoverage_sim: ~starts must read \"x,y,yaw; x,y,yaw; ...\" (got \"%s\")",
                starts_text.c_str());
      return false;
    }
    if (names_.empty())
      for (std::size_t i = 0; i < config_.starts.size(); ++i)
        names_.push_back("robot_" + std::to_string(i));
    if (names_.size() != config_.starts.size()) {
      ROS_FATAL("discoverage_sim: %zu robot names but %zu starts", names_.size(),
                config_.starts.size());
      return false;
    }
    for (const std::string& n : abort_first)
      if (std::find(names_.begin(), names_.end(), n) == names_.end())
        ROS_WARN("discoverage_sim: ~abort_first_goal names '%s', not a robot", n.c_str());
    std::string error;
    world_ = dc_ros::SimWorld::make(config_, error);
    if (!world_) {
      ROS_FATAL("discoverage_sim: %s", error.c_str());
      return false;
    }
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    update_pub_ = nh_.advertise<map_msgs::OccupancyGridUpdate>("map_updates", 10);
    stats_pub_ = pnh_.advertise<std_msgs::Float64MultiArray>("stats", 10);
    if (lock_step_) step_pub_ = nh_.advertise<std_msgs::Float64MultiArray>(step_topic_, 1, true);
    commands_.resize(names_.size());
    // Lock-step: one command per robot and iteration, none may be dropped.
    const unsigned queue = lock_step_ ? 10 : 1;
    for (std::size_t i = 0; i < names_.size(); ++i)
      subs_.push_back(nh_.subscribe<geometry_msgs::Twist>(
          names_[i] + "/cmd_vel", queue, [this, i](const geometry_msgs::Twist::ConstPtr& m) {
            onCommand(i, *m);
          }));
    if (offer_move_base_) {
      goals_.resize(names_.size());
      for (std::size_t i = 0; i < names_.size(); ++i) {
        GoalServer& gs = goals_[i];
        gs.abort_next = std::find(abort_first.begin(), abort_first.end(), names_[i]) !=
                        abort_first.end();
        gs.server = std::make_unique<MoveBaseServer>(nh_, names_[i] + "/move_base", false);
        gs.server->registerGoalCallback([this, i] { onGoal(i); });
        gs.server->registerPreemptCallback([this, i] {
          goals_[i].active = false;
          goals_[i].server->setPreempted();
        });
        gs.server->start();
      }
    }
    world_->sense();
    publishMap();
    publishTf();
    ROS_INFO("discoverage_sim: %zu robots on %s, %.1f Hz%s", names_.size(), map_file.c_str(),
             rate_, lock_step_ ? ", lock-step" : "");
    if (lock_step_) {
      publishStats();
      announceStep();
      // tf only for viewers: the explore node takes lock-step poses from the step message.
      timer_ = nh_.createTimer(ros::Duration(0.5), [this](const ros::TimerEvent&) { publishTf(); });
    } else {
      timer_ = nh_.createTimer(ros::Duration(1.0 / rate_), &SimNode::onTimer, this);
    }
    return true;
  }

 private:
  void publishMap() {
    nav_msgs::OccupancyGrid m;
    const dc_ros::GridInfo g = world_->grid();
    m.header.frame_id = frame_;
    m.header.stamp = ros::Time::now();
    m.info.map_load_time = m.header.stamp;
    m.info.resolution = static_cast<float>(g.resolution);
    m.info.width = static_cast<unsigned>(g.width);
    m.info.height = static_cast<unsigned>(g.height);
    m.info.origin.position.x = g.origin_x;
    m.info.origin.position.y = g.origin_y;
    m.info.origin.orientation.w = 1.0;
    m.data = world_->belief();
    map_pub_.publish(m);
    last_map_ = m.header.stamp;
  }

  void publishTf() {
    const ros::Time now = ros::Time::now();
    std::vector<geometry_msgs::TransformStamped> ts;
    for (std::size_t i = 0; i < names_.size(); ++i) {
      const dc_ros::Pose2D p = world_->pose(static_cast<int>(i));
      geometry_msgs::TransformStamped t;
      t.header.stamp = now;
      t.header.frame_id = frame_;
      t.child_frame_id = names_[i] + "/" + base_frame_;
      t.transform.translation.x = p.x;
      t.transform.translation.y = p.y;
      t.transform.rotation.z = std::sin(0.5 * p.yaw);
      t.transform.rotation.w = std::cos(0.5 * p.yaw);
      ts.push_back(t);
    }
    tf_.sendTransform(ts);
  }

  void onGoal(std::size_t robot) {
    GoalServer& gs = goals_[robot];
    const auto goal = gs.server->acceptNewGoal();
    if (!goal) return;
    const auto& pose = goal->target_pose;
    if (!pose.header.frame_id.empty() && pose.header.frame_id != frame_) {
      gs.active = false;
      gs.server->setAborted(move_base_msgs::MoveBaseResult(),
                            "goals must be in the frame " + frame_);
      return;
    }
    gs.x = pose.pose.position.x;
    gs.y = pose.pose.position.y;
    gs.active = true;
    if (gs.abort_next) {  // a navigation stack that fails, for tests of blacklisting
      gs.abort_next = false;
      gs.active = false;
      ROS_INFO("discoverage_sim: %s: aborting goal (%.2f, %.2f) as told (~abort_first_goal)",
               names_[robot].c_str(), gs.x, gs.y);
      gs.server->setAborted(move_base_msgs::MoveBaseResult(), "aborted as told");
    }
  }

  // Every robot with a goal steps along its geodesic path; the others are left alone.
  void stepGoals(double dt) {
    for (std::size_t i = 0; i < goals_.size(); ++i) {
      GoalServer& gs = goals_[i];
      if (!gs.active) continue;
      const dc_ros::GoalProgress p = world_->stepToward(static_cast<int>(i), gs.x, gs.y,
                                                        goal_speed_ * dt, goal_tolerance_);
      if (p == dc_ros::GoalProgress::Arrived) {
        gs.active = false;
        gs.server->setSucceeded();
      } else if (p == dc_ros::GoalProgress::Unreachable) {
        gs.active = false;
        gs.server->setAborted(move_base_msgs::MoveBaseResult(),
                              "no known free path to the goal");
      }
    }
  }

  void onCommand(std::size_t robot, const geometry_msgs::Twist& m) {
    commands_[robot] = {m.linear.x, m.angular.z, ros::Time::now(), true};
    if (!lock_step_) return;
    if (max_iterations_ > 0 && iteration_ >= max_iterations_) return;
    for (const Command& c : commands_)
      if (!c.fresh) return;
    step(false);
    announceStep();
  }

  // Lock-step: [iteration, map updates published so far, x, y, yaw of every robot] [m, rad],
  // latched. The explore node decides for this iteration once it has applied that many updates,
  // from these exact poses (no tf quaternion between the world's yaw and the decision).
  void announceStep() {
    std_msgs::Float64MultiArray m;
    m.data = {static_cast<double>(iteration_), static_cast<double>(updates_published_)};
    for (int i = 0; i < world_->robotCount(); ++i) {
      const dc_ros::Pose2D p = world_->pose(i);
      m.data.insert(m.data.end(), {p.x, p.y, p.yaw});
    }
    for (Command& c : commands_) c.fresh = false;
    step_pub_.publish(m);
  }

  void onTimer(const ros::TimerEvent&) { step(true); }

  // `watchdog`: a robot whose command is older than cmd_timeout stops, as a real base's does.
  // In lock-step every robot's command is the one of this iteration.
  void step(bool watchdog) {
    const ros::Time now = ros::Time::now();
    const double dt = 1.0 / rate_;
    motions_.resize(names_.size());
    for (std::size_t i = 0; i < names_.size(); ++i) {
      Command c = commands_[i];
      if (watchdog && (now - c.stamp).toSec() > cmd_timeout_) c = {};
      // A robot driving to a goal follows its path, not cmd_vel.
      if (i < goals_.size() && goals_[i].active) c = {};
      motions_[i] = {c.linear * dt, c.angular * dt};
    }
    cut_moves_ += world_->moveAll(motions_);
    stepGoals(dt);
    ++iteration_;
    const dc_ros::BeliefWindow w = world_->sense();
    if (w.width > 0) {
      map_msgs::OccupancyGridUpdate u;
      u.header.frame_id = frame_;
      u.header.stamp = now;
      u.x = w.x0;
      u.y = w.y0;
      u.width = static_cast<unsigned>(w.width);
      u.height = static_cast<unsigned>(w.height);
      u.data = w.cells;
      update_pub_.publish(u);
      ++updates_published_;
    }
    // The whole map now and then, as SLAM packages do: late subscribers miss earlier updates.
    // Not in lock-step: there every update must reach the explore node in order.
    if (!lock_step_ && (now - last_map_).toSec() >= map_period_) publishMap();
    publishTf();
    publishStats();
    if (lock_step_ && max_iterations_ > 0 && iteration_ == max_iterations_)
      ROS_INFO("discoverage_sim: iteration limit %d reached, the world stops", max_iterations_);
  }

  // [explored fraction of the reachable free area, moves cut short so far, iteration]
  void publishStats() {
    std_msgs::Float64MultiArray s;
    s.data = {world_->exploredFraction(), static_cast<double>(cut_moves_),
              static_cast<double>(iteration_)};
    stats_pub_.publish(s);
  }

  ros::NodeHandle nh_, pnh_;
  dc_ros::WorldConfig config_;
  std::unique_ptr<dc_ros::SimWorld> world_;
  std::vector<std::string> names_;
  std::vector<Command> commands_;
  std::vector<dc_ros::Motion> motions_;
  std::vector<GoalServer> goals_;
  std::vector<ros::Subscriber> subs_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Publisher map_pub_, update_pub_, stats_pub_, step_pub_;
  ros::Timer timer_;
  ros::Time last_map_;
  std::string frame_, base_frame_, step_topic_;
  double rate_ = 10.0, map_period_ = 2.0, cmd_timeout_ = 0.5;
  bool lock_step_ = false, offer_move_base_ = true;
  double goal_speed_ = 0.5, goal_tolerance_ = 0.02;  // [m/s], [m]
  int max_iterations_ = 0;  // lock-step: the world stops after this many steps (0: never)
  long cut_moves_ = 0, iteration_ = 0, updates_published_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "discoverage_sim");
  SimNode node;
  if (!node.init()) return 1;
  ros::spin();
  return 0;
}
