// discoverage_sim_node: the project's simulator behind the interface of a real team, so the whole
// loop runs on one machine without Gazebo or Stage. Ground truth from a map file; robots driven by
// <robot>/cmd_vel; the team's shared map published as a latched `map` plus `map_updates` windows;
// poses on tf (global_frame -> <robot>/base_link). Wiring only: the world is sim_world.hpp.
// C++17, like the explore node (ROS 1 message headers do not compile as C++20).
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "name_list.hpp"
#include "sim_world.hpp"

namespace {

struct Command {
  double linear = 0.0;   // [m/s]
  double angular = 0.0;  // [rad/s]
  ros::Time stamp;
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
    std::string error;
    world_ = dc_ros::SimWorld::make(config_, error);
    if (!world_) {
      ROS_FATAL("discoverage_sim: %s", error.c_str());
      return false;
    }
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    update_pub_ = nh_.advertise<map_msgs::OccupancyGridUpdate>("map_updates", 10);
    stats_pub_ = pnh_.advertise<std_msgs::Float64MultiArray>("stats", 10);
    commands_.resize(names_.size());
    for (std::size_t i = 0; i < names_.size(); ++i)
      subs_.push_back(nh_.subscribe<geometry_msgs::Twist>(
          names_[i] + "/cmd_vel", 1, [this, i](const geometry_msgs::Twist::ConstPtr& m) {
            commands_[i] = {m->linear.x, m->angular.z, ros::Time::now()};
          }));
    world_->sense();
    publishMap();
    publishTf();
    ROS_INFO("discoverage_sim: %zu robots on %s, %.1f Hz", names_.size(), map_file.c_str(), rate_);
    timer_ = nh_.createTimer(ros::Duration(1.0 / rate_), &SimNode::step, this);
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

  void step(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    const double dt = 1.0 / rate_;
    for (std::size_t i = 0; i < names_.size(); ++i) {
      Command c = commands_[i];
      // A silent controller stops the robot, as a real base's watchdog does.
      if ((now - c.stamp).toSec() > cmd_timeout_) c = {};
      if (!world_->move(static_cast<int>(i), c.linear * dt, c.angular * dt)) ++cut_moves_;
    }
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
    }
    // The whole map now and then, as SLAM packages do: late subscribers miss earlier updates.
    if ((now - last_map_).toSec() >= map_period_) publishMap();
    publishTf();
    std_msgs::Float64MultiArray s;
    s.data = {world_->exploredFraction(), static_cast<double>(cut_moves_)};
    stats_pub_.publish(s);
  }

  ros::NodeHandle nh_, pnh_;
  dc_ros::WorldConfig config_;
  std::unique_ptr<dc_ros::SimWorld> world_;
  std::vector<std::string> names_;
  std::vector<Command> commands_;
  std::vector<ros::Subscriber> subs_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Publisher map_pub_, update_pub_, stats_pub_;
  ros::Timer timer_;
  ros::Time last_map_;
  std::string frame_, base_frame_;
  double rate_ = 10.0, map_period_ = 2.0, cmd_timeout_ = 0.5;
  long cut_moves_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "discoverage_sim");
  SimNode node;
  if (!node.init()) return 1;
  ros::spin();
  return 0;
}
