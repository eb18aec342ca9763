#pragma once

/// Reading steps that several components' config readers share (sensor_sim, ins_bridge, vehicle_sim, common/terrain,
/// the runner): written once here so that the same key means the same check, and fails with the same words.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/config/config.h"

namespace terrlab::config {

/// Whether `text` can name a participant, a scenario or a vehicle: one or more letters, digits, '_', '-' or '.'
/// (it becomes a DDS participant name, a process name or part of a file name).
bool is_name(std::string_view text);

/// Fails at `key` unless is_name(name): "must be letters, digits, '_', '-' or '.', got '<name>'".
void check_name(const Section& s, std::string_view key, const std::string& name);

/// An angle key given in degrees, kept in radians: `rad` is the default (shown in degrees) and the result.
void get_deg(Section& s, std::string_view key, double& rad, const Check& check = {});

/// Each mapping of a list (Section::list) read into a new T by `read(Section&, T&)`, checked for unknown keys and
/// appended to `out`.
template <class T, class Read>
void read_entries(std::vector<Section> entries, std::vector<T>& out, Read read) {
  for (Section& e : entries) {
    T item;
    read(e, item);
    e.finish();
    out.push_back(std::move(item));
  }
}

}  // namespace terrlab::config
