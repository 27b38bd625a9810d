#pragma once
// How the robots of a run talk to each other (docs/model.md, "Communication").
//
// `ideal`: one shared belief map updated in lock-step by every robot (the paper's model).
// `limited`: every robot senses into its own map and plans on it with the last heard positions of
// the others. Each iteration, after the robots have moved:
//  * links: robots j and i are in direct contact when their true distance is <= `range` and, with
//    `line_of_sight`, the straight segment between them crosses no truth obstacle; with `relay`
//    they are in contact when a chain of direct links joins them (multi-hop over the team);
//  * robots are visited in index order. Robot i first takes the messages due now from senders
//    j < i, then senses, then sends to every robot in contact one message: its position beacon
//    and the cells of its own map that became known since the last successful exchange with that
//    receiver (in the order they became known, the receiver's own contributions left out), at most
//    `bandwidth` cells. A message is lost with probability `loss` (then the cells are offered
//    again next time) and otherwise arrives `latency` iterations later. Finally every robot takes
//    the messages due now from senders j > i. With infinite range, no latency, no loss and
//    unlimited bandwidth every robot's map thus changes in the same order as the shared map and
//    the run equals the ideal run bit for bit.
// The loss draws come from their own generator derived from the seed, so the dynamics' noise
// stream does not depend on the communication settings.

#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

#include "discoverage/core/enum_names.hpp"

namespace dc {

enum class CommModel : std::uint8_t { Ideal, Limited };
inline constexpr EnumNames<CommModel, 2> kCommModelNames{
    {{{CommModel::Ideal, "ideal"}, {CommModel::Limited, "limited"}}}};
inline std::string_view toString(CommModel m) { return kCommModelNames.name(m); }
inline std::optional<CommModel> parseCommModel(std::string_view text) {
  return kCommModelNames.parse(text);
}

/// Communication settings; the link settings are read only under CommModel::Limited.
struct CommConfig {
  CommModel model = CommModel::Ideal;
  double range = std::numeric_limits<double>::infinity();  ///< [m], >= 0, infinity allowed
  bool line_of_sight = false;  ///< links need a clear straight segment on the truth
  bool relay = false;          ///< contact over chains of direct links
  int latency = 0;             ///< [iterations] from sending to delivery, >= 0
  double loss = 0.0;           ///< probability [0, 1] that a message is lost
  int bandwidth = 0;           ///< [cells per iteration per link], >= 0; 0 = unlimited
  /// [iterations] >= 0: a robot leaves out of its partition the robots it has not heard of for
  /// longer than this, so that frontiers near a stale position are not left to a robot that may
  /// be far away by now. 0 = auto: the iterations a robot needs to move one sensing range
  /// (ceil(r / v)), and always more than `latency`; see forgetAfter().
  int forget_after = 0;

  bool operator==(const CommConfig&) const = default;
};

/// The age [iterations] beyond which a last heard position is left out of a robot's partition:
/// `config.forget_after`, or for 0 ceil(sensor_range / speed); at least latency + 1, so that a
/// robot in contact never forgets the others (sensor_range [m] > 0, speed [m/iteration] > 0).
int forgetAfter(const CommConfig& config, double sensor_range, double speed);

/// Seed of the message-loss generator of a run seeded `seed` (splitmix64 of a tagged seed, so it
/// is independent of the dynamics generator seeded `seed`).
std::uint64_t commGeneratorSeed(std::uint64_t seed);
/// Seed of the generator that draws the robots' decision phase offsets.
std::uint64_t phaseGeneratorSeed(std::uint64_t seed);

}  // namespace dc
