#include "protocols/checkpoint_file.hpp"

#include <algorithm>
#include <limits>

#include "core/atomic_file.hpp"
#include "core/hdf5_file.hpp"
#include "core/provenance.hpp"

namespace anisogran {

namespace {

constexpr const char* kFormat = "checkpoint";
constexpr const char* kEngine = "/engine";
constexpr const char* kCursor = "/cursor";
constexpr const char* kSeries = "/series";
constexpr const char* kList = "/engine/neighbor_list";

std::vector<double> flat(const Vec3& v) { return {v[0], v[1], v[2]}; }
std::vector<std::int64_t> widened(const std::vector<std::int32_t>& v) {
  return {v.begin(), v.end()};
}

class EngineReader {
 public:
  EngineReader(const hdf5::FileReader& reader) : reader_(reader) {}
  std::vector<double> doubles(const std::string& name, std::size_t expected_size = 0) const {
    const std::string dataset = std::string(kEngine) + "/" + name;
    auto array = reader_.float64_dataset(dataset);
    if (expected_size && array.values.size() != expected_size)
      reader_.fail(dataset, "has " + std::to_string(array.values.size()) + " values, expected " +
                                std::to_string(expected_size));
    return std::move(array.values);
  }
  Vec3 vec3(const std::string& name) const {
    const std::vector<double> v = doubles(name, 3);
    return {v[0], v[1], v[2]};
  }
  std::vector<std::int32_t> indices(const std::string& name) const {
    const std::string dataset = std::string(kEngine) + "/" + name;
    std::vector<std::int32_t> out;
    for (const std::int64_t k : reader_.int64_dataset(dataset).values) {
      if (k < 0 || k > std::numeric_limits<std::int32_t>::max())
        reader_.fail(dataset, "has the index " + std::to_string(k) + " (out of range)");
      out.push_back(static_cast<std::int32_t>(k));
    }
    return out;
  }
  std::int64_t integer(const std::string& name) const {
    return reader_.integer_attribute(kEngine, name);
  }
  double number(const std::string& name) const { return reader_.float_attribute(kEngine, name); }

 private:
  const hdf5::FileReader& reader_;
};

}  // namespace

std::string checkpoint_path(const std::string& out) { return out + ".checkpoint.h5"; }

void write_checkpoint(const std::string& path, const std::string& identity, const SavedRun& saved) {
  // On disk at once, and kept when the run fails: it exists to be resumed from.
  const WriteAtOnce at_once(WriteAtOnce::OnFailure::keep);
  Provenance provenance;
  provenance.tool = "checkpoint";
  provenance.tool_version = kVersion;
  provenance.created = utc_now_iso8601();
  const EngineState& engine = saved.engine;
  hdf5::write_file(path, kFormat, kCheckpointFormatVersion, provenance, [&](hdf5::FileWriter& w) {
    w.string_attribute("/", "identity", identity);
    w.string_array_attribute("/", "written", saved.written);
    w.group(kEngine);
    const auto doubles = [&](const std::string& name, const std::vector<double>& values) {
      w.float64_dataset(std::string(kEngine) + "/" + name, values, {values.size()});
    };
    const auto integers = [&](const std::string& name, const std::vector<std::int64_t>& values) {
      w.int64_dataset(std::string(kEngine) + "/" + name, values);
    };
    integers("input_index", widened(engine.input_index));
    doubles("position", engine.position);
    doubles("velocity", engine.velocity);
    doubles("force", engine.force);
    if (!engine.angular_velocity.empty()) {  // a scene with a tangential law
      doubles("angular_velocity", engine.angular_velocity);
      doubles("torque", engine.torque);
      doubles("tangential_displacement", engine.tangential_displacement);
    }
    doubles("box_lengths", flat(engine.box.lengths));
    doubles("box_strain", flat(engine.box.strain));
    doubles("rate", flat(engine.rate));
    doubles("path_start_lengths", flat(engine.path_start_lengths));
    doubles("path_start_strain", flat(engine.path_start_strain));
    std::vector<double> segments;  // per segment: rate x, y, z, duration
    for (const StrainSegment& segment : engine.path)
      segments.insert(segments.end(),
                      {segment.rate[0], segment.rate[1], segment.rate[2], segment.duration});
    doubles("path", segments);
    w.float_attribute(kEngine, "time_step", engine.time_step);
    w.float_attribute(kEngine, "time", engine.time);
    w.float_attribute(kEngine, "time_base", engine.time_base);
    w.integer_attribute(kEngine, "step", engine.step);
    w.integer_attribute(kEngine, "step_base", engine.step_base);
    w.integer_attribute(kEngine, "path_start_step", engine.path_start_step);
    w.integer_attribute(kEngine, "path_steps", engine.path_steps);
    if (engine.lowest_undriven_energy)
      w.float_attribute(kEngine, "lowest_undriven_energy", *engine.lowest_undriven_energy);
    const NeighborList::Saved& list = engine.list;
    w.group(kList);
    w.float_attribute(kList, "range", list.range);
    w.integer_attribute(kList, "builds", list.builds);
    doubles("neighbor_list/reference_lengths", flat(list.reference_lengths));
    doubles("neighbor_list/reference_position", list.reference_position);
    integers("neighbor_list/first", widened(list.first));
    integers("neighbor_list/partner", widened(list.partner));
    integers("neighbor_list/partner_first", widened(list.partner_first));
    integers("neighbor_list/partner_pairs", widened(list.partner_pairs));
    integers("neighbor_list/image", {list.image.begin(), list.image.end()});
    w.group(kCursor);
    for (const auto& [name, value] : saved.cursor) w.float_attribute(kCursor, name, value);
    if (saved.series) write_series_group(w, kSeries, *saved.series);
  });
}

SavedRun read_checkpoint(const std::string& path, const std::string& identity) {
  const hdf5::FileReader reader(path, kFormat, kCheckpointFormatVersion);
  if (reader.string_attribute("/", "identity") != identity)
    throw UsageError(path +
                     ": the checkpoint belongs to another run (other inputs or options); "
                     "remove it or run without --resume");
  const EngineReader read(reader);
  SavedRun saved;
  saved.written = reader.string_array_attribute("/", "written");
  EngineState& engine = saved.engine;
  engine.input_index = read.indices("input_index");
  const std::size_t n = engine.input_index.size();
  engine.position = read.doubles("position", 3 * n);
  engine.velocity = read.doubles("velocity", 3 * n);
  engine.force = read.doubles("force", 3 * n);
  if (reader.exists(std::string(kEngine) + "/angular_velocity")) {
    engine.angular_velocity = read.doubles("angular_velocity", 3 * n);
    engine.torque = read.doubles("torque", 3 * n);
    engine.tangential_displacement = read.doubles("tangential_displacement");
  }
  engine.box.lengths = read.vec3("box_lengths");
  engine.box.strain = read.vec3("box_strain");
  engine.rate = read.vec3("rate");
  engine.path_start_lengths = read.vec3("path_start_lengths");
  engine.path_start_strain = read.vec3("path_start_strain");
  const std::vector<double> segments = read.doubles("path");
  if (segments.size() % 4 != 0) reader.fail("/engine/path", "expected 4 values per segment");
  for (std::size_t s = 0; s < segments.size(); s += 4)
    engine.path.push_back({Vec3(segments[s], segments[s + 1], segments[s + 2]), segments[s + 3]});
  engine.time_step = read.number("time_step");
  engine.time = read.number("time");
  engine.time_base = read.number("time_base");
  engine.step = read.integer("step");
  engine.step_base = read.integer("step_base");
  engine.path_start_step = read.integer("path_start_step");
  engine.path_steps = read.integer("path_steps");
  const auto engine_attributes = reader.attribute_names(kEngine);
  if (std::find(engine_attributes.begin(), engine_attributes.end(), "lowest_undriven_energy") !=
      engine_attributes.end())
    engine.lowest_undriven_energy = read.number("lowest_undriven_energy");
  NeighborList::Saved& list = engine.list;
  list.range = reader.float_attribute(kList, "range");
  list.builds = reader.integer_attribute(kList, "builds");
  list.reference_lengths = read.vec3("neighbor_list/reference_lengths");
  list.reference_position = read.doubles("neighbor_list/reference_position", 3 * n);
  list.first = read.indices("neighbor_list/first");
  list.partner = read.indices("neighbor_list/partner");
  list.partner_first = read.indices("neighbor_list/partner_first");
  list.partner_pairs = read.indices("neighbor_list/partner_pairs");
  for (const std::int32_t code : read.indices("neighbor_list/image"))
    list.image.push_back(static_cast<std::uint8_t>(std::min(code, 255)));
  for (const std::string& name : reader.attribute_names(kCursor))
    saved.cursor[name] = reader.float_attribute(kCursor, name);
  if (reader.exists(kSeries)) saved.series = read_series_group(reader, kSeries);
  return saved;
}

}  // namespace anisogran
