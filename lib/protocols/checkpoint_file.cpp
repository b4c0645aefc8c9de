#include "protocols/checkpoint_file.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <type_traits>

#include "core/atomic_file.hpp"
#include "core/hdf5_file.hpp"
#include "core/provenance.hpp"
#include "engine/saved_fields.hpp"

namespace anisogran {

namespace {

constexpr const char* kFormat = "checkpoint";
constexpr const char* kEngine = "/engine";
constexpr const char* kCursor = "/cursor";
constexpr const char* kSeries = "/series";

template <class T>
constexpr bool kUnknownMember = false;

// Writes the members of a saved struct (engine/saved_fields.hpp) into the group `group`, each by
// its type: numbers and counters as attributes of the group (an unset optional not at all),
// vectors and arrays as float64 or int64 datasets in it (indices widened), the strain path as 4
// values per segment (rate x, y, z, duration), the neighbour list as a group of its own. The
// members only a tangential law has are left out of a frictionless run's file.
class FieldWriter {
 public:
  FieldWriter(hdf5::FileWriter& writer, std::string group, bool tangential)
      : writer_(writer), group_(std::move(group)), tangential_(tangential) {}

  template <class T>
  void operator()(const char* name, const T& member, FieldTraits traits = {}) const {
    if (traits.tangential_only && !tangential_) return;
    const std::string dataset = group_ + "/" + name;
    if constexpr (std::is_same_v<T, double>) {
      writer_.float_attribute(group_, name, member);
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      writer_.integer_attribute(group_, name, member);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (member) writer_.float_attribute(group_, name, *member);
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      writer_.float64_dataset(dataset, member, {member.size()});
    } else if constexpr (std::is_same_v<T, Vec3>) {
      writer_.float64_dataset(dataset, {member[0], member[1], member[2]}, {3});
    } else if constexpr (std::is_same_v<T, std::vector<std::int32_t>> ||
                         std::is_same_v<T, std::vector<std::uint8_t>>) {
      writer_.int64_dataset(dataset, {member.begin(), member.end()});
    } else if constexpr (std::is_same_v<T, StrainPath>) {
      std::vector<double> segments;
      for (const StrainSegment& segment : member.segments())
        segments.insert(segments.end(),
                        {segment.rate[0], segment.rate[1], segment.rate[2], segment.duration});
      writer_.float64_dataset(dataset, segments, {segments.size()});
    } else if constexpr (std::is_same_v<T, NeighborList::Saved>) {
      writer_.group(dataset);
      NeighborList::Saved::visit_fields(member, FieldWriter(writer_, dataset, tangential_));
    } else {
      static_assert(kUnknownMember<T>, "a member type the checkpoint file does not know");
    }
  }

 private:
  hdf5::FileWriter& writer_;
  std::string group_;
  bool tangential_;
};

// Reads what FieldWriter wrote, checking the lengths: three values per particle where the traits
// say so (the particle count is that of input_index, the first member read), 3 for a vector, 4
// per segment for the strain path, and indices within int32. A member only a tangential law has
// is read when the file has it (restore() checks that the scene and the saved run agree).
class FieldReader {
 public:
  FieldReader(const hdf5::FileReader& reader, std::string group,
              const std::vector<std::int32_t>& input_index)
      : reader_(reader), group_(std::move(group)), input_index_(input_index) {}

  template <class T>
  void operator()(const char* name, T& member, FieldTraits traits = {}) const {
    const std::string dataset = group_ + "/" + name;
    if (traits.tangential_only && !reader_.exists(dataset)) return;
    if constexpr (std::is_same_v<T, double>) {
      member = reader_.float_attribute(group_, name);
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      member = reader_.integer_attribute(group_, name);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      const std::vector<std::string> names = reader_.attribute_names(group_);
      if (std::find(names.begin(), names.end(), name) != names.end())
        member = reader_.float_attribute(group_, name);
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      member = doubles(dataset, traits.three_per_particle ? 3 * input_index_.size() : 0);
    } else if constexpr (std::is_same_v<T, Vec3>) {
      const std::vector<double> v = doubles(dataset, 3);
      member = {v[0], v[1], v[2]};
    } else if constexpr (std::is_same_v<T, std::vector<std::int32_t>>) {
      member = indices(dataset);
    } else if constexpr (std::is_same_v<T, std::vector<std::uint8_t>>) {
      // Codes above 255 become 255, which the list refuses like any code out of range.
      for (const std::int32_t code : indices(dataset))
        member.push_back(static_cast<std::uint8_t>(std::min(code, 255)));
    } else if constexpr (std::is_same_v<T, StrainPath>) {
      const std::vector<double> segments = doubles(dataset);
      if (segments.size() % 4 != 0) reader_.fail(dataset, "expected 4 values per segment");
      for (std::size_t s = 0; s < segments.size(); s += 4)
        member.then(Vec3(segments[s], segments[s + 1], segments[s + 2]), segments[s + 3]);
    } else if constexpr (std::is_same_v<T, NeighborList::Saved>) {
      NeighborList::Saved::visit_fields(member, FieldReader(reader_, dataset, input_index_));
    } else {
      static_assert(kUnknownMember<T>, "a member type the checkpoint file does not know");
    }
  }

 private:
  std::vector<double> doubles(const std::string& dataset, std::size_t expected_size = 0) const {
    auto array = reader_.float64_dataset(dataset);
    if (expected_size && array.values.size() != expected_size)
      reader_.fail(dataset, "has " + std::to_string(array.values.size()) + " values, expected " +
                                std::to_string(expected_size));
    return std::move(array.values);
  }
  std::vector<std::int32_t> indices(const std::string& dataset) const {
    std::vector<std::int32_t> out;
    for (const std::int64_t k : reader_.int64_dataset(dataset).values) {
      if (k < 0 || k > std::numeric_limits<std::int32_t>::max())
        reader_.fail(dataset, "has the index " + std::to_string(k) + " (out of range)");
      out.push_back(static_cast<std::int32_t>(k));
    }
    return out;
  }

  const hdf5::FileReader& reader_;
  std::string group_;
  const std::vector<std::int32_t>& input_index_;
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
  hdf5::write_file(path, kFormat, kCheckpointFormatVersion, provenance, [&](hdf5::FileWriter& w) {
    w.string_attribute("/", "identity", identity);
    w.string_array_attribute("/", "written", saved.written);
    w.group(kEngine);
    EngineState::visit_fields(saved.engine,
                              FieldWriter(w, kEngine, saved.engine.has_tangential_law()));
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
  SavedRun saved;
  saved.written = reader.string_array_attribute("/", "written");
  EngineState::visit_fields(saved.engine, FieldReader(reader, kEngine, saved.engine.input_index));
  for (const std::string& name : reader.attribute_names(kCursor))
    saved.cursor[name] = reader.float_attribute(kCursor, name);
  if (reader.exists(kSeries)) saved.series = read_series_group(reader, kSeries);
  return saved;
}

}  // namespace anisogran
