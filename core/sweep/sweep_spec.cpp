// SPDX-License-Identifier: MIT
#include "core/sweep/sweep_spec.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/analysis/analysis_yaml.hpp"
#include "core/scene/embedded.hpp"
#include "core/util/input_error.hpp"
#include "core/util/yaml_reader.hpp"

namespace demcheck {
namespace {

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "", "cannot open the " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

InputError node_error(const std::string& file, const YAML::Node& n, const std::string& path, const std::string& msg) {
  const YAML::Mark m = n.Mark();
  return InputError(file, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1, path, msg);
}

// The `set:` or `vary:` map's entries as (dotted key, value) pairs in document order.
std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& map, const std::string& file,
                                                        const std::string& path) {
  if (!map.IsMap()) throw node_error(file, map, path, "expected a map of dotted scene keys to values");
  std::vector<std::pair<std::string, YAML::Node>> out;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos)
      throw node_error(file, kv.first, path, "'" + key + "' is not a dotted scene key such as drive.mean_shear_rate");
    out.emplace_back(key, kv.second);
  }
  return out;
}

std::string last_part(const std::string& key) { return key.substr(key.rfind('.') + 1); }

}  // namespace

SweepSpec load_sweep_text(const std::string& text, const std::string& name, const std::string& dir) {
  const YamlDoc doc = YamlDoc::from_string(text, name);
  const MapReader root = doc.root();
  SweepSpec sp;
  sp.source = name;
  sp.name = root.required<std::string>("sweep");
  sp.label = root.optional<std::string>("label", sp.name);
  root.allow("scene");
  const YAML::Node scene = doc.node()["scene"];
  if (!scene) throw root.error_here("scene: expected the base scene (a file, embedded:NAME or a map)");
  if (scene.IsMap()) {
    sp.base = YAML::Clone(scene);
    sp.base_name = name + ": scene";
  } else if (scene.IsScalar()) {
    const std::string s = scene.Scalar();
    const std::string prefix = "embedded:";
    std::string base_text;
    if (s.rfind(prefix, 0) == 0) {
      base_text = embedded_scene_text(s.substr(prefix.size()));
      if (base_text.empty()) throw root.error("scene", "no embedded scene '" + s.substr(prefix.size()) + "' (demcheck scenes)");
      sp.base_name = s;
    } else {
      const std::filesystem::path p = std::filesystem::path(s).is_absolute() ? std::filesystem::path(s)
                                                                            : std::filesystem::path(dir) / s;
      sp.base_name = p.string();
      base_text = read_text(sp.base_name, "base scene");
    }
    sp.base = YamlDoc::from_string(base_text, sp.base_name).node();
  } else {
    throw root.error("scene", "expected a file name, embedded:NAME or the scene as a map");
  }

  sp.analysis.bootstrap.resamples = 200;
  if (auto a = root.optional_map("analysis")) read_analysis_options(*a, sp.analysis);
  sp.jobs = root.positive_or<int>("jobs", 0);

  std::vector<SweepMember> members;
  root.allow("vary");
  if (const YAML::Node vary = doc.node()["vary"]) {
    // The cartesian product, the first key varying slowest.
    std::vector<SweepMember> acc(1);
    acc[0].analysis = sp.analysis;
    for (const auto& [key, values] : entries(vary, name, "vary")) {
      if (!values.IsSequence() || values.size() == 0)
        throw node_error(name, values, "vary." + key, "expected a non-empty list of values");
      std::vector<SweepMember> next;
      for (const SweepMember& m : acc)
        for (const auto& v : values) {
          if (!v.IsScalar()) throw node_error(name, v, "vary." + key, "expected scalar values");
          SweepMember n = m;
          n.name += (n.name.empty() ? "" : "_") + last_part(key) + v.Scalar();
          n.set.emplace_back(key, v);
          next.push_back(n);
        }
      acc = std::move(next);
    }
    members.insert(members.end(), acc.begin(), acc.end());
  }
  if (root.has("members")) {
    const std::vector<MapReader> list = root.list_of_maps("members");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const MapReader& m = list[i];
      SweepMember sm;
      sm.name = m.required<std::string>("name");
      sm.analysis = sp.analysis;
      m.allow("set");
      if (const YAML::Node set = doc.node()["members"][i]["set"])
        sm.set = entries(set, name, "members[" + std::to_string(i) + "].set");
      if (auto a = m.optional_map("analysis")) read_analysis_options(*a, sm.analysis);
      members.push_back(sm);
    }
  }
  if (members.empty()) throw root.error_here("a sweep needs `vary:` or `members:`");

  if (root.has("seeds")) {
    const std::vector<std::int64_t> seeds = root.list<std::int64_t>("seeds");
    if (seeds.empty()) throw root.error("seeds", "expected at least one seed");
    std::vector<SweepMember> seeded;
    for (const SweepMember& m : members)
      for (std::int64_t s : seeds) {
        SweepMember n = m;
        n.name += "_seed" + std::to_string(s);
        n.set.emplace_back("particles.seed", YAML::Node(s));
        seeded.push_back(n);
      }
    members = std::move(seeded);
  }
  std::set<std::string> names;
  for (const SweepMember& m : members) {
    for (char c : m.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
        throw root.error_here("member name '" + m.name + "': use letters, digits, '_', '-' and '.' only (it names a folder)");
    if (!names.insert(m.name).second) throw root.error_here("two members are named '" + m.name + "'");
  }
  sp.members = std::move(members);
  root.finish();
  return sp;
}

SweepSpec load_sweep_file(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return load_sweep_text(read_text(path, "sweep file"), path, dir.empty() ? "." : dir);
}

SweepSpec load_sweep(const std::string& path_or_embedded) {
  const std::string prefix = "embedded:";
  if (path_or_embedded.rfind(prefix, 0) == 0) {
    const std::string n = path_or_embedded.substr(prefix.size());
    return load_sweep_text(embedded_text(embedded_sweeps(), n, "sweep"), path_or_embedded);
  }
  return load_sweep_file(path_or_embedded);
}

std::string member_scene_text(const SweepSpec& spec, const SweepMember& m) {
  YAML::Node root = YAML::Clone(spec.base);
  for (const auto& [key, value] : m.set) {
    YAML::Node cur = root;
    std::string rest = key;
    while (true) {
      const auto dot = rest.find('.');
      const std::string part = rest.substr(0, dot);
      const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
      if (cur.IsSequence() != index)
        throw InputError(spec.source, 0, 0, "", "member " + m.name + ": " + key + ": '" + part + "' " +
                                                    (index ? "indexes a list, but the scene has no list there"
                                                           : "names a key, but the scene has a list there (use its index)"));
      if (index && std::stoul(part) >= cur.size())
        throw InputError(spec.source, 0, 0, "", "member " + m.name + ": " + key + ": index " + part +
                                                    " is past the end of a list of " + std::to_string(cur.size()));
      if (dot == std::string::npos) {
        if (index) cur[std::stoul(part)] = YAML::Clone(value);
        else cur[part] = YAML::Clone(value);
        break;
      }
      YAML::Node next = index ? cur[std::stoul(part)] : cur[part];
      cur.reset(next);
      rest = rest.substr(dot + 1);
    }
  }
  YAML::Emitter e;
  e << root;
  return "# member " + m.name + " of sweep " + spec.name + " (" + spec.source + "): " + spec.base_name +
         " with the member's keys set\n" + std::string(e.c_str()) + "\n";
}

}  // namespace demcheck
