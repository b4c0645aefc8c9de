#include "interchange/lammps.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include "core/atomic_text.hpp"
#include "core/provenance.hpp"
#include "core/state_io.hpp"
#include "measures/packing.hpp"

namespace anisogran {

namespace {

// LAMMPS' default build stores atom IDs as 32-bit integers (tagint), from 1.
constexpr std::int64_t kLargestId = std::numeric_limits<std::int32_t>::max() - 1;

std::string lammps_id(const PackingState& state, std::size_t i, const std::string& path) {
  const std::int64_t id = state.particles.id[i];
  if (id < 0 || id > kLargestId)
    throw Error(path + ": particle " + std::to_string(i) + " has id " + std::to_string(id) +
                ": expected an id in [0, " + std::to_string(kLargestId) +
                "] (LAMMPS atom ID = id + 1, a 32-bit integer)");
  return std::to_string(id + 1);
}

std::string vector_text(const Vec3& v) {
  return exact_number(v.x()) + " " + exact_number(v.y()) + " " + exact_number(v.z());
}

// Reads a text file as numbered lines, for messages "<path>: line K: ...".
class Lines {
 public:
  explicit Lines(const std::string& path) : path_(path) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open the file");
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
  }
  std::size_t size() const { return lines_.size(); }
  const std::string& operator[](std::size_t k) const { return lines_[k]; }
  [[noreturn]] void fail(std::size_t k, const std::string& problem) const {
    throw Error(path_ + ": line " + std::to_string(k + 1) + ": " + problem);
  }
  [[noreturn]] void fail(const std::string& problem) const { throw Error(path_ + ": " + problem); }

  // The words of line k before any '#'.
  std::vector<std::string> words(std::size_t k) const {
    std::istringstream in(lines_[k].substr(0, lines_[k].find('#')));
    std::vector<std::string> out;
    for (std::string word; in >> word;) out.push_back(word);
    return out;
  }
  double number(std::size_t k, const std::string& word, const std::string& what) const {
    double value = 0;
    const auto result = std::from_chars(word.data(), word.data() + word.size(), value);
    if (result.ec != std::errc() || result.ptr != word.data() + word.size() ||
        !std::isfinite(value))
      fail(k, what + " = '" + word + "': expected a finite number");
    return value;
  }
  std::int64_t integer(std::size_t k, const std::string& word, const std::string& what) const {
    std::int64_t value = 0;
    const auto result = std::from_chars(word.data(), word.data() + word.size(), value);
    if (result.ec != std::errc() || result.ptr != word.data() + word.size())
      fail(k, what + " = '" + word + "': expected a whole number");
    return value;
  }
  // A LAMMPS atom ID (>= 1) as the state's id (ID - 1).
  std::int64_t state_id(std::size_t k, const std::string& word) const {
    const std::int64_t id = integer(k, word, "atom ID");
    if (id < 1) fail(k, "atom ID " + word + ": expected an ID >= 1");
    return id - 1;
  }

 private:
  std::string path_;
  std::vector<std::string> lines_;
};

bool is_blank(const std::vector<std::string>& words) { return words.empty(); }

// Box [lo, hi) of one axis as a length, and positions shifted by lo.
struct Bounds {
  Vec3 low = Vec3::Zero(), high = Vec3::Zero();
  bool seen[3] = {false, false, false};
};

void finish_box(const Lines& lines, const Bounds& bounds, PackingState& state) {
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (!bounds.seen[a]) lines.fail(std::string("no ") + axis[a] + "lo " + axis[a] + "hi bounds");
    state.box.lengths[a] = bounds.high[a] - bounds.low[a];
    if (!(state.box.lengths[a] > 0))
      lines.fail(std::string(axis[a]) + " bounds " + exact_number(bounds.low[a]) + " " +
                 exact_number(bounds.high[a]) + ": expected lo < hi");
  }
  for (Vec3& position : state.particles.position) {
    if (bounds.low != Vec3::Zero()) position -= bounds.low;
    position = state.box.wrap(position);
  }
}

// A file's angular velocities become the state's where any is nonzero: a rotating (frictional)
// state, whose contact history, which no LAMMPS data or dump file holds, starts empty (every
// tangential spring at zero, as LAMMPS itself starts from a data file). All zero: the state has
// none, as a frictionless one, and a frictional scene starts it at rest (docs/format.md).
void keep_rotation(Particles& particles, std::vector<Vec3>& angular) {
  if (std::any_of(angular.begin(), angular.end(),
                  [](const Vec3& omega) { return omega != Vec3::Zero(); }))
    particles.angular_velocity = std::move(angular);
}

}  // namespace

std::string lammps_scene_commands(const Scene& scene) {
  const LammpsNormalModel model = scene.normal->lammps_model();
  // Without a tangential law, linear_nohistory with zero coefficients: frictionless.
  const std::string tangential =
      scene.tangential ? scene.tangential->lammps_model(model) : "linear_nohistory 0 0";
  std::string commands = "pair_style granular\npair_coeff * * " + model.normal + " tangential " +
                         tangential + " damping " + model.damping + "\n";
  for (const auto& effect : scene.effects) commands += effect->lammps_commands();
  return commands;
}

void write_lammps_data(const std::string& path, const PackingState& state) {
  const Particles& particles = state.particles;
  std::ostringstream text;
  text << "LAMMPS data file (units si, atom_style sphere) of an anisogran " << kVersion
       << " packing state: step " << state.step << " time " << exact_number(state.time)
       << " strain " << vector_text(state.box.strain) << "\n";
  if (!state.scene_yaml.empty()) {
    std::istringstream commands(
        lammps_scene_commands(parse_scene(state.scene_yaml, path + ": the state's scene")));
    text << "# the scene in LAMMPS (after read_data, units si, atom_style sphere):\n";
    for (std::string line; std::getline(commands, line);) text << "#   " << line << "\n";
  }
  text << "\n" << particles.size() << " atoms\n1 atom types\n\n";
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    text << "0 " << exact_number(state.box.lengths[a]) << " " << axis[a] << "lo " << axis[a]
         << "hi\n";
  text << "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double radius = particles.radius[i];
    text << lammps_id(state, i, path) << " 1 " << exact_number(2.0 * radius) << " "
         << exact_number(particles.mass[i] / sphere_volume(radius)) << " "
         << vector_text(particles.position[i]) << " # mass " << exact_number(particles.mass[i])
         << "\n";
  }
  text << "\nVelocities\n\n";
  for (std::size_t i = 0; i < particles.size(); ++i)
    text << lammps_id(state, i, path) << " " << vector_text(particles.velocity[i]) << " "
         << (particles.angular_velocity.empty() ? std::string("0 0 0")
                                                : vector_text(particles.angular_velocity[i]))
         << "\n";
  write_text_atomically(path, text.str());
}

PackingState read_lammps_data(const std::string& path) {
  const Lines lines(path);
  if (lines.size() == 0) lines.fail("empty file, expected a LAMMPS data file");
  PackingState state;
  std::smatch match;
  static const std::regex ours(R"(step (\S+) time (\S+) strain (\S+) (\S+) (\S+))");
  static const std::regex theirs(R"(timestep = (\d+))");
  if (std::regex_search(lines[0], match, ours)) {
    state.step = lines.integer(0, match[1], "step");
    state.time = lines.number(0, match[2], "time");
    for (int a = 0; a < 3; ++a) state.box.strain[a] = lines.number(0, match[3 + a], "strain");
  } else if (std::regex_search(lines[0], match, theirs)) {
    state.step = lines.integer(0, match[1], "timestep");  // LAMMPS write_data's title
  }

  std::int64_t atoms = -1;
  Bounds bounds;
  std::size_t k = 1;
  for (; k < lines.size(); ++k) {  // the header: until the first section
    const auto words = lines.words(k);
    if (is_blank(words)) continue;
    if (std::isalpha(static_cast<unsigned char>(words[0][0]))) break;
    if (words.size() == 2 && words[1] == "atoms") atoms = lines.integer(k, words[0], "atoms");
    for (int a = 0; a < 3; ++a) {
      const std::string lo = std::string(1, "xyz"[a]) + "lo", hi = std::string(1, "xyz"[a]) + "hi";
      if (words.size() == 4 && words[2] == lo && words[3] == hi) {
        bounds.low[a] = lines.number(k, words[0], lo);
        bounds.high[a] = lines.number(k, words[1], hi);
        bounds.seen[a] = true;
      }
    }
    if (words.size() == 6 && words[3] == "xy")
      lines.fail(k, "a triclinic box (xy xz yz): expected an orthogonal periodic box");
  }
  if (atoms < 1) lines.fail("no 'N atoms' line with N >= 1 in the header");
  const auto n = static_cast<std::size_t>(atoms);

  std::map<std::int64_t, std::size_t> index_of_id;
  bool have_atoms = false;
  std::string section;
  std::vector<Vec3> angular;  // wx wy wz of the Velocities section, by particle
  for (; k < lines.size(); ++k) {
    const auto words = lines.words(k);
    if (is_blank(words)) continue;
    if (std::isalpha(static_cast<unsigned char>(words[0][0]))) {
      section = words[0] == "Pair" || words[0] == "PairIJ" ? "Coeffs" : words[0];
      if (section == "Atoms") {
        const std::string style =
            lines[k].find('#') == std::string::npos ? "" : lines[k].substr(lines[k].find('#') + 1);
        if (style.find_first_not_of(' ') != std::string::npos &&
            style.substr(style.find_first_not_of(' '), 6) != "sphere")
          lines.fail(k, "Atoms section of style '" + style + "': expected atom_style sphere");
        if (have_atoms) lines.fail(k, "a second Atoms section");
        have_atoms = true;
        state.particles.resize(0);
        angular.assign(n, Vec3::Zero());
      } else if (section != "Velocities" && section != "Masses" && section != "Coeffs") {
        lines.fail(k, "section '" + words[0] +
                          "': expected only Atoms, Velocities, Masses (atom_style sphere)");
      }
      continue;
    }
    if (section == "Atoms") {
      if (words.size() != 7 && words.size() != 10)
        lines.fail(k, std::to_string(words.size()) +
                          " columns: expected 'ID type diameter density x y z [ix iy iz]' "
                          "(atom_style sphere)");
      Particles& p = state.particles;
      const std::size_t i = p.size();
      if (i == n) lines.fail(k, "more atoms than the header's " + std::to_string(n));
      p.resize(i + 1);
      p.id[i] = lines.state_id(k, words[0]);
      if (!index_of_id.emplace(p.id[i], i).second)
        lines.fail(k, "atom ID " + words[0] + " appears twice: expected unique IDs");
      const double diameter = lines.number(k, words[2], "diameter");
      const double density = lines.number(k, words[3], "density");
      if (!(diameter > 0)) lines.fail(k, "diameter " + words[2] + ": expected a sphere, > 0 m");
      if (!(density > 0)) lines.fail(k, "density " + words[3] + ": expected > 0 kg/m^3");
      p.radius[i] = diameter / 2;
      p.mass[i] = density * sphere_volume(p.radius[i]);
      // The exact mass this file was written with, where it still agrees with the density.
      static const std::regex mass_comment(R"(#\s*mass\s+(\S+))");
      if (std::regex_search(lines[k], match, mass_comment)) {
        const double exact = lines.number(k, match[1], "mass");
        if (std::abs(exact - p.mass[i]) <= 1e-12 * p.mass[i]) p.mass[i] = exact;
      }
      for (int a = 0; a < 3; ++a) p.position[i][a] = lines.number(k, words[4 + a], "position");
      p.velocity[i] = Vec3::Zero();
    } else if (section == "Velocities") {
      if (!have_atoms) lines.fail(k, "Velocities before Atoms");
      if (words.size() != 7)
        lines.fail(k, std::to_string(words.size()) +
                          " columns: expected 'ID vx vy vz wx wy wz' (atom_style sphere)");
      const auto found = index_of_id.find(lines.state_id(k, words[0]));
      if (found == index_of_id.end()) lines.fail(k, "atom ID " + words[0] + " has no Atoms line");
      for (int a = 0; a < 3; ++a) {
        state.particles.velocity[found->second][a] = lines.number(k, words[1 + a], "velocity");
        angular[found->second][a] = lines.number(k, words[4 + a], "angular velocity");
      }
    }
  }
  if (!have_atoms) lines.fail("no Atoms section");
  keep_rotation(state.particles, angular);
  if (state.particles.size() != n)
    lines.fail(std::to_string(state.particles.size()) + " Atoms lines, the header says " +
               std::to_string(n) + " atoms");
  finish_box(lines, bounds, state);
  check_state_values(state, path + ": as a packing state");
  return state;
}

void write_lammps_dump(const std::string& path, const PackingState& state) {
  const Particles& particles = state.particles;
  std::ostringstream text;
  text << "ITEM: TIMESTEP\n"
       << state.step << "\nITEM: TIME\n"
       << exact_number(state.time) << "\nITEM: NUMBER OF ATOMS\n"
       << particles.size() << "\nITEM: BOX BOUNDS pp pp pp\n";
  for (int a = 0; a < 3; ++a) text << "0 " << exact_number(state.box.lengths[a]) << "\n";
  const bool rotating = !particles.angular_velocity.empty();
  text << "ITEM: ATOMS id type x y z vx vy vz radius mass"
       << (rotating ? " omegax omegay omegaz" : "") << "\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    text << lammps_id(state, i, path) << " 1 " << vector_text(particles.position[i]) << " "
         << vector_text(particles.velocity[i]) << " " << exact_number(particles.radius[i]) << " "
         << exact_number(particles.mass[i]);
    if (rotating) text << " " << vector_text(particles.angular_velocity[i]);
    text << "\n";
  }
  write_text_atomically(path, text.str());
}

PackingState read_lammps_dump(const std::string& path) {
  const Lines lines(path);
  std::size_t last = lines.size();  // the last frame's "ITEM: TIMESTEP"
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (lines[k].rfind("ITEM: TIMESTEP", 0) == 0) last = k;
  if (last == lines.size()) lines.fail("no 'ITEM: TIMESTEP': expected a LAMMPS dump file");

  PackingState state;
  Bounds bounds;
  std::int64_t atoms = -1;
  std::size_t k = last;
  const auto value_line = [&](const std::string& item) {
    if (++k >= lines.size()) lines.fail(k - 1, "ITEM: " + item + " without a value");
    const auto words = lines.words(k);
    if (words.size() != 1) lines.fail(k, "expected one value after ITEM: " + item);
    return words[0];
  };
  for (; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      state.step = lines.integer(k + 1, value_line("TIMESTEP"), "timestep");
    } else if (line.rfind("ITEM: TIME", 0) == 0) {
      state.time = lines.number(k + 1, value_line("TIME"), "time");
    } else if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      atoms = lines.integer(k + 1, value_line("NUMBER OF ATOMS"), "number of atoms");
    } else if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      std::istringstream flags(line.substr(16));
      std::vector<std::string> words;
      for (std::string word; flags >> word;) words.push_back(word);
      if (words.size() != 3 || words[0] != "pp" || words[1] != "pp" || words[2] != "pp")
        lines.fail(k, "'" + line + "': expected an orthogonal box periodic in x, y, z (pp pp pp)");
      for (int a = 0; a < 3; ++a) {
        if (++k >= lines.size()) lines.fail(k - 1, "box bounds missing");
        const auto bound = lines.words(k);
        if (bound.size() != 2) lines.fail(k, "expected 'lo hi'");
        bounds.low[a] = lines.number(k, bound[0], "lo");
        bounds.high[a] = lines.number(k, bound[1], "hi");
        bounds.seen[a] = true;
      }
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream header(line.substr(11));
      std::map<std::string, std::size_t> column;
      std::size_t columns = 0;
      for (std::string word; header >> word;) column[word] = columns++;
      const auto has = [&](const char* name) { return column.count(name) > 0; };
      const char* position[3][3] = {{"x", "y", "z"}, {"xu", "yu", "zu"}, {"xs", "ys", "zs"}};
      const char* velocity[3] = {"vx", "vy", "vz"};
      int kind = -1;
      for (int c = 0; c < 3 && kind < 0; ++c)
        if (has(position[c][0]) && has(position[c][1]) && has(position[c][2])) kind = c;
      for (const char* needed : {"id", "radius", "mass"})
        if (!has(needed))
          lines.fail(k, std::string("no '") + needed +
                            "' column: expected a dump with id, x y z, radius and mass "
                            "(dump custom ... id type x y z vx vy vz radius mass)");
      if (kind < 0) lines.fail(k, "no position columns: expected x y z, xu yu zu or xs ys zs");
      if (atoms < 1) lines.fail(k, "no 'ITEM: NUMBER OF ATOMS' >= 1 before the atoms");
      const bool velocities = has("vx") && has("vy") && has("vz");
      const char* omega[3] = {"omegax", "omegay", "omegaz"};
      const bool rotations = has("omegax") && has("omegay") && has("omegaz");
      std::vector<Vec3> angular(static_cast<std::size_t>(std::max<std::int64_t>(atoms, 0)),
                                Vec3::Zero());
      const auto n = static_cast<std::size_t>(atoms);
      if (k + n >= lines.size())
        lines.fail(k, "the frame ends before its " + std::to_string(n) + " atoms");
      std::map<std::int64_t, std::size_t> index_of_id;
      Particles& p = state.particles;
      p.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t line_index = k + 1 + i;
        const auto words = lines.words(line_index);
        if (words.size() != columns)
          lines.fail(line_index, std::to_string(words.size()) + " values, the ATOMS line names " +
                                     std::to_string(columns));
        const auto word = [&](const char* name) { return words[column.at(name)]; };
        p.id[i] = lines.state_id(line_index, word("id"));
        if (!index_of_id.emplace(p.id[i], i).second)
          lines.fail(line_index, "atom ID " + word("id") + " appears twice: expected unique IDs");
        p.radius[i] = lines.number(line_index, word("radius"), "radius");
        p.mass[i] = lines.number(line_index, word("mass"), "mass");
        for (int a = 0; a < 3; ++a) {
          p.position[i][a] = lines.number(line_index, word(position[kind][a]), position[kind][a]);
          p.velocity[i][a] =
              velocities ? lines.number(line_index, word(velocity[a]), velocity[a]) : 0.0;
          if (rotations) angular[i][a] = lines.number(line_index, word(omega[a]), omega[a]);
        }
      }
      keep_rotation(p, angular);
      for (std::size_t j = k + 1 + n; j < lines.size(); ++j)
        if (!is_blank(lines.words(j))) lines.fail(j, "text after the last frame's atoms");
      if (kind == 2) {  // scaled: x = lo + s (hi - lo)
        for (Vec3& x : p.position)
          for (int a = 0; a < 3; ++a)
            x[a] = bounds.low[a] + x[a] * (bounds.high[a] - bounds.low[a]);
      }
      finish_box(lines, bounds, state);
      check_state_values(state, path + ": as a packing state");
      return state;
    }
  }
  lines.fail("the last frame has no 'ITEM: ATOMS' section");
}

}  // namespace anisogran
