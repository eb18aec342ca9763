#include "scenarios/runner/commands/keys_command.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>

#include "scenarios/runner/scenario_keys.h"

namespace terrlab::runner {
namespace {

using config::Key;
using config::KeyRow;

constexpr const char* kTop = "top";  ///< the group of top-level values (name, seed, duration_s, step_s)

/// The group a row is listed in: its top-level section, or kTop for a top-level value.
std::string group_of(const KeyRow& row) {
  const bool value = row.path.find_first_of(".[") == std::string::npos && row.key->type() != config::KeyType::kMap &&
                     row.key->type() != config::KeyType::kList;
  return value ? kTop : config::section_of(row.path);
}

struct Cells {
  std::string key, type, def, unit, values, doc;
};

Cells cells_of(const KeyRow& row) {
  const Key& k = *row.key;
  Cells c;
  c.key = row.path;
  c.type = k.type_text();
  switch (k.default_kind()) {
    case Key::Default::kNone: c.def = "-"; break;
    case Key::Default::kValue: c.def = k.default_text(); break;
    case Key::Default::kNote: c.def = "(" + k.default_text() + ")"; break;
    case Key::Default::kRequired: c.def = "required"; break;
  }
  c.unit = k.unit().empty() ? "-" : k.unit();
  c.values = k.value_check().text();
  if (c.values.empty()) c.values = "-";
  c.doc = k.doc_line();
  if (!row.conditions.empty()) {
    std::string when;
    for (const auto& cond : row.conditions) when += (when.empty() ? "" : ", ") + cond.path + ": " + cond.value;
    c.doc += " (only with " + when + ")";
  }
  return c;
}

void print_text(const std::vector<Cells>& rows, std::ostream& out) {
  Cells head{"KEY", "TYPE", "DEFAULT", "UNIT", "VALUES", "DOC"};
  std::size_t w[5] = {head.key.size(), head.type.size(), head.def.size(), head.unit.size(), head.values.size()};
  for (const Cells& c : rows) {
    w[0] = std::max(w[0], c.key.size());
    w[1] = std::max(w[1], c.type.size());
    w[2] = std::max(w[2], c.def.size());
    w[3] = std::max(w[3], c.unit.size());
    w[4] = std::max(w[4], c.values.size());
  }
  auto line = [&](const Cells& c) {
    auto pad = [](const std::string& s, std::size_t n) { return s + std::string(n - s.size() + 2, ' '); };
    out << pad(c.key, w[0]) << pad(c.type, w[1]) << pad(c.def, w[2]) << pad(c.unit, w[3]) << pad(c.values, w[4])
        << c.doc << "\n";
  };
  line(head);
  for (const Cells& c : rows) line(c);
}

/// A Markdown table cell: '|' escaped, code in backticks where it helps.
std::string md(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

void print_md(const std::string& group, const std::vector<Cells>& rows, std::ostream& out) {
  out << "### " << group << "\n\n| key | type | default | unit | values | doc |\n|---|---|---|---|---|---|\n";
  for (const Cells& c : rows) {
    out << "| `" << c.key << "` | " << md(c.type) << " | " << md(c.def) << " | " << md(c.unit) << " | "
        << md(c.values) << " | " << md(c.doc) << " |\n";
  }
}

}  // namespace

std::vector<std::string> key_sections(const config::KeyTable& root) {
  std::vector<std::string> out;
  for (const KeyRow& row : config::flatten(root)) {
    const std::string g = group_of(row);
    if (std::find(out.begin(), out.end(), g) == out.end()) out.push_back(g);
  }
  return out;
}

int print_keys(const config::KeyTable& root, const KeysOptions& options, std::ostream& out, std::ostream& err) {
  const std::vector<std::string> sections = key_sections(root);
  if (!options.section.empty() && std::find(sections.begin(), sections.end(), options.section) == sections.end()) {
    std::string known;
    for (const auto& s : sections) known += (known.empty() ? "" : ", ") + s;
    err << "terrlab scenario keys: no section '" << options.section << "'; the sections are: " << known << "\n";
    return 2;
  }
  std::map<std::string, std::vector<Cells>> groups;
  for (const KeyRow& row : config::flatten(root)) groups[group_of(row)].push_back(cells_of(row));
  bool first = true;
  for (const std::string& g : sections) {
    if (!options.section.empty() && g != options.section) continue;
    if (!first) out << "\n";
    first = false;
    if (options.format == "md") {
      print_md(g, groups[g], out);
    } else {
      print_text(groups[g], out);
    }
  }
  return 0;
}

void add_scenario_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<KeysOptions>();
  CLI::App* scenario = app.add_subcommand("scenario", "About scenario files");
  scenario->require_subcommand(1);
  CLI::App* keys = scenario->add_subcommand(
      "keys", "Print every key a scenario accepts: type, default, unit, range or choices, doc (from the readers' tables)");
  keys->add_option("section", options->section, "only this top-level section (top: name, seed, duration_s, step_s)");
  keys->add_option("--format", options->format, "text (aligned columns) or md (Markdown tables)")
      ->check(CLI::IsMember({"text", "md"}))
      ->capture_default_str();
  keys->callback([options, &exit_code] { exit_code = print_keys(scenario_keys(), *options, std::cout, std::cerr); });
}

}  // namespace terrlab::runner
