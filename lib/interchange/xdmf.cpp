#include "interchange/xdmf.hpp"

#include <filesystem>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/atomic_text.hpp"
#include "core/hdf5_file.hpp"
#include "core/state_io.hpp"

namespace anisogran {

namespace fs = std::filesystem;

namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  return out;
}

// The dataset's shape as XDMF Dimensions ("9261 3"), or empty when the state has no such dataset.
std::string dimensions_of(const hdf5::FileReader& reader, const std::string& dataset,
                          bool integer) {
  if (!reader.exists(dataset)) return {};
  const auto shape =
      integer ? reader.int64_dataset(dataset).shape : reader.float64_dataset(dataset).shape;
  std::ostringstream text;
  for (std::size_t k = 0; k < shape.size(); ++k) text << (k == 0 ? "" : " ") << shape[k];
  return text.str();
}

}  // namespace

std::string sidecar_path(const std::string& state_path) {
  return fs::path(state_path).replace_extension(".xdmf").string();
}

std::string sidecar_text(const std::string& state_path, const std::string& sidecar_folder) {
  // The state this run wrote may still be its temporary, waiting for the run's other outputs
  // (core/atomic_file.hpp, OutputGroup); the sidecar names state_path all the same.
  const std::string content = written_content(state_path);
  const PackingState state = read_state(content);  // a valid state, or an Error naming it
  const hdf5::FileReader reader(content, "packing-state", kStateFormatVersion,
                                kOldestStateFormatVersion);
  const std::size_t n = state.particles.size();

  std::error_code error;
  const fs::path folder =
      fs::weakly_canonical(sidecar_folder.empty() ? "." : sidecar_folder, error);
  fs::path file = fs::weakly_canonical(state_path, error);
  if (!error) {
    const fs::path relative = file.lexically_relative(folder);
    if (!relative.empty()) file = relative;
  }
  const std::string href = file.string();
  if (href.find(':') != std::string::npos)
    throw Error(state_path + ": cannot be named in an XDMF sidecar: its path '" + href +
                "' contains ':', which XDMF reads as the file/dataset separator");

  const auto item = [&](const std::string& dataset, const std::string& dimensions,
                        const char* number_type) {
    return "<DataItem Dimensions=\"" + dimensions + "\" NumberType=\"" + number_type +
           "\" Precision=\"8\" Format=\"HDF\">" + escaped(href) + ":" + dataset + "</DataItem>";
  };
  const std::string count = std::to_string(n);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" ?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<!-- anisogran packing state " << escaped(href)
      << ": spheres in the periodic box [0, L) with L = (" << exact_number(state.box.lengths.x())
      << ", " << exact_number(state.box.lengths.y()) << ", " << exact_number(state.box.lengths.z())
      << ") m, step " << state.step << " -->\n"
      << "<Xdmf Version=\"3.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Uniform\">\n";
  const std::string vertex = dimensions_of(reader, "/particles/vertex", true);
  if (!vertex.empty())
    xml << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << count
        << "\" NodesPerElement=\"1\">\n"
        << "        " << item("/particles/vertex", vertex, "Int") << "\n"
        << "      </Topology>\n";
  else
    xml << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << count
        << "\" NodesPerElement=\"1\"/>\n";
  xml << "      <Geometry GeometryType=\"XYZ\">\n"
      << "        "
      << item("/particles/position", dimensions_of(reader, "/particles/position", false), "Float")
      << "\n      </Geometry>\n";
  const struct {
    const char* name;
    const char* dataset;
    const char* type;  // XDMF AttributeType
    bool integer;
  } attributes[] = {
      {"radius", "/particles/radius", "Scalar", false},
      {"mass", "/particles/mass", "Scalar", false},
      {"id", "/particles/id", "Scalar", true},
      {"velocity", "/particles/velocity", "Vector", false},
      {"contacts", "/particles/contacts", "Scalar", true},
      {"stress", "/particles/stress", "Tensor", false},
  };
  for (const auto& attribute : attributes) {
    const std::string dimensions = dimensions_of(reader, attribute.dataset, attribute.integer);
    if (dimensions.empty()) continue;  // an optional field this state does not store
    xml << "      <Attribute Name=\"" << attribute.name << "\" AttributeType=\"" << attribute.type
        << "\" Center=\"Node\">\n"
        << "        " << item(attribute.dataset, dimensions, attribute.integer ? "Int" : "Float")
        << "\n      </Attribute>\n";
  }
  xml << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return xml.str();
}

void write_sidecar(const std::string& sidecar, const std::string& state_path) {
  const std::string text = sidecar_text(state_path, fs::path(sidecar).parent_path().string());
  refuse_to_overwrite_inputs(sidecar, {state_path});
  write_text_atomically(sidecar, text);
}

}  // namespace anisogran
