#pragma once
// Strict YAML reading shared by the scenario and sweep parsers (internal to io): every error is an
// InputError "file:line: key: what is wrong".

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

#include "discoverage/core/closest_name.hpp"
#include "discoverage/io/errors.hpp"

namespace dc::io::yaml {

[[noreturn]] inline void fail(std::string_view file, const YAML::Node& node, std::string_view key,
                       std::string_view what) {
  const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  throw InputError(std::string(file), std::string(key) + ": " + std::string(what), line);
}

/// The text of a mapping key; keys must be plain names (`? [a]` is an error, not a crash).
inline std::string key(std::string_view file, const YAML::Node& k, std::string_view where) {
  if (!k.IsScalar()) fail(file, k, where.empty() ? "key" : where, "keys must be plain names");
  return k.as<std::string>();
}

inline void checkKeys(std::string_view file, const YAML::Node& map, std::string_view what,
               std::initializer_list<std::string_view> allowed) {
  if (!map.IsMap()) fail(file, map, what, "expected a mapping of keys");
  for (const auto& kv : map) {
    const std::string name = key(file, kv.first, what);
    bool ok = false;
    std::string list;
    for (const auto a : allowed) {
      ok = ok || a == name;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok)
      fail(file, kv.first, what.empty() ? name : std::string(what) + "." + name,
           "unknown key (expected one of: " + list + ")" + didYouMean(name, allowed));
  }
}

template <class T>
T scalar(std::string_view file, const YAML::Node& n, std::string_view key,
         std::string_view expected) {
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(file, n, key, "expected " + std::string(expected));
  }
}

inline double number(std::string_view file, const YAML::Node& n, std::string_view key, bool allow_zero) {
  const double v = scalar<double>(file, n, key, "a number");
  if (!std::isfinite(v) || v < 0.0 || (!allow_zero && v == 0.0))
    fail(file, n, key, allow_zero ? "must be >= 0" : "must be > 0");
  return v;
}

inline int whole(std::string_view file, const YAML::Node& n, std::string_view key, long long min,
          long long max) {
  const long long v = scalar<long long>(file, n, key, "a whole number");
  if (v < min || v > max)
    fail(file, n, key, "must be between " + std::to_string(min) + " and " + std::to_string(max));
  return static_cast<int>(v);
}

}  // namespace dc::io::yaml
