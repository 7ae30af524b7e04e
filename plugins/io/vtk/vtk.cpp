// Result writer: each body's panels as VTK XML PolyData (.vtp, ASCII) for
// ParaView, with per-panel fields: normal, area, and the amplitude and phase
// of the pressure of every radiation mode and heading; one file per body and
// frequency, indexed by a .pvd collection with omega as the time value
// (docs/results.md, "VTK"). The format is plain XML (VTK's file-formats
// documentation): no VTK library is needed to write it.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "hydra/dofs.hpp"
#include "hydra/error.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/io/text.hpp"

namespace {

namespace fs = std::filesystem;

// The panels' vertices merged where they coincide exactly (neighbouring
// panels share them, so ParaView sees one connected surface), and each
// panel's corners as indices into them.
struct Surface {
  std::vector<hydra::Vec3> points;
  std::vector<std::vector<long long>> cells;
};

Surface surface(const std::vector<hydra::Panel>& panels) {
  Surface s;
  std::map<std::array<double, 3>, long long> index;
  for (const auto& p : panels) {
    std::vector<long long> cell;
    for (int k = 0; k < p.vertex_count; ++k) {
      const hydra::Vec3& v = p.vertices[k];
      const auto [it, added] = index.try_emplace({v.x(), v.y(), v.z()}, static_cast<long long>(s.points.size()));
      if (added) s.points.push_back(v);
      cell.push_back(it->second);
    }
    s.cells.push_back(std::move(cell));
  }
  return s;
}

// Text for an XML attribute value (body and run names are the user's).
std::string xml_attribute(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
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
      default:
        out += c;
    }
  }
  return out;
}

// One named per-panel field of 1 or 3 components.
struct CellField {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

// Shortest text that reads back to the same double.
void write_array(std::ostream& out, const std::string& attributes, const std::vector<double>& values) {
  out << "        <DataArray type=\"Float64\" " << attributes << " format=\"ascii\">\n          ";
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? " " : "") << fmt::format("{}", values[i]);
  out << "\n        </DataArray>\n";
}

void write_vtp(const fs::path& file, const Surface& s, const std::vector<CellField>& fields, double omega) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <PolyData>\n";
  if (!std::isnan(omega)) {
    out << "    <FieldData>\n";
    write_array(out, "Name=\"omega\" NumberOfTuples=\"1\"", {omega});
    out << "    </FieldData>\n";
  }
  out << fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
      "NumberOfPolys=\"{}\">\n",
      s.points.size(), s.cells.size());
  std::vector<double> xyz;
  for (const auto& p : s.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  out << "      <Points>\n";
  write_array(out, "Name=\"Points\" NumberOfComponents=\"3\"", xyz);
  out << "      </Points>\n      <Polys>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n"
      << "          ";
  long long offset = 0;
  std::string offsets;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    for (std::size_t k = 0; k < s.cells[c].size(); ++k) out << (c + k ? " " : "") << s.cells[c][k];
    offset += static_cast<long long>(s.cells[c].size());
    offsets += (c ? " " : "") + std::to_string(offset);
  }
  out << "\n        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n          "
      << offsets << "\n        </DataArray>\n      </Polys>\n      <CellData Normals=\"normal\" Scalars=\"area\">\n";
  for (const auto& f : fields)
    write_array(out, fmt::format("Name=\"{}\" NumberOfComponents=\"{}\"", xml_attribute(f.name), f.components),
                f.values);
  out << "      </CellData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  hydra::text::write_file(file, out.str(), "VTK surface");
}

std::vector<CellField> geometry_fields(const std::vector<hydra::Panel>& panels) {
  CellField normal{"normal", 3, {}}, area{"area", 1, {}};
  for (const auto& p : panels) {
    normal.values.insert(normal.values.end(), {p.normal.x(), p.normal.y(), p.normal.z()});
    area.values.push_back(p.area);
  }
  return {normal, area};
}

// |p| and its phase in degrees (a lead over the incident elevation at the
// origin, e^{i omega t}) of one column's rows [first, first + count).
void add_pressure(std::vector<CellField>& fields, const std::string& name, const Eigen::MatrixXcd& p,
                  Eigen::Index column, Eigen::Index first, Eigen::Index count) {
  CellField abs{name + "_abs", 1, {}}, phase{name + "_phase_deg", 1, {}};
  for (Eigen::Index r = first; r < first + count; ++r) {
    abs.values.push_back(std::abs(p(r, column)));
    phase.values.push_back(std::arg(p(r, column)) * 180.0 / std::numbers::pi);
  }
  fields.push_back(std::move(abs));
  fields.push_back(std::move(phase));
}

// The fields of body b at one frequency: every radiation mode of every body
// (they all press on b's panels), then every heading's diffraction.
std::vector<CellField> pressure_fields(const hydra::RunResults& r, const hydra::PanelPressures& p, std::size_t b) {
  const auto& bodies = r.panel_fields.bodies;
  const Eigen::Index first = r.panel_fields.first_row(b), count = static_cast<Eigen::Index>(bodies[b].panels.size());
  std::vector<CellField> fields = geometry_fields(bodies[b].panels);
  for (std::size_t j = 0; j < 6 * bodies.size(); ++j) {
    const std::string mode = bodies.size() == 1 ? hydra::dof_name(j) : bodies[j / 6].body + "_" + hydra::dof_name(j);
    add_pressure(fields, "pressure_radiation_" + mode, p.radiation, static_cast<Eigen::Index>(j), first, count);
  }
  for (std::size_t h = 0; h < r.headings_deg.size(); ++h)
    add_pressure(fields, fmt::format("pressure_diffraction_beta_{}", r.headings_deg[h]), p.diffraction,
                 static_cast<Eigen::Index>(h), first, count);
  return fields;
}

// NAME_BODY.pvd and NAME_BODY/NNN.vtp for the frequencies of one Green function.
void write_collection(const hydra::RunResults& r, const std::string& green, std::size_t b, const fs::path& directory,
                      const std::string& stem) {
  const Surface s = surface(r.panel_fields.bodies[b].panels);
  std::vector<std::pair<double, std::string>> steps;
  for (const auto& p : r.panel_fields.frequencies) {
    if (p.green != green) continue;
    const std::string name = fmt::format("{}/{:03d}.vtp", stem, steps.size());
    if (steps.empty()) fs::create_directories(directory / stem);
    write_vtp(directory / name, s, pressure_fields(r, p, b), p.omega);
    steps.emplace_back(p.omega, name);
  }
  if (steps.empty()) return;
  const fs::path pvd = directory / (stem + ".pvd");
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const auto& [omega, name] : steps)
    out << fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", omega,
                       xml_attribute(name));
  out << "  </Collection>\n</VTKFile>\n";
  hydra::text::write_file(pvd, out.str(), "VTK collection");
}

class VtkWriter final : public hydra::ResultWriter {
 public:
  // Per body: NAME_BODY.vtp (geometry), and NAME_BODY.pvd with NAME_BODY/NNN.vtp
  // per regular frequency of the first Green function (NAME_BODY_GREEN for the others).
  void write(const hydra::RunResults& results, const fs::path& directory) const override {
    const auto& bodies = results.panel_fields.bodies;
    if (bodies.empty())
      throw hydra::Error(
          "vtk: the run kept no panel fields (RunResults::panel_fields is empty): run through the "
          "pipeline, which fills them for writers that need them");
    std::vector<std::string> greens;
    for (const auto& p : results.panel_fields.frequencies)
      if (std::find(greens.begin(), greens.end(), p.green) == greens.end()) greens.push_back(p.green);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const std::string stem = results.name + "_" + bodies[b].body;
      write_vtp(directory / (stem + ".vtp"), surface(bodies[b].panels), geometry_fields(bodies[b].panels),
                std::nan(""));
      for (std::size_t g = 0; g < greens.size(); ++g)
        write_collection(results, greens[g], b, directory, g == 0 ? stem : stem + "_" + greens[g]);
    }
  }
};

}  // namespace

HYDRA_PLUGIN({.name = "vtk",
              .version = "1.0.0",
              .summary = "ParaView files: each body's panels (.vtp) with normal, area and the pressure amplitude and "
                         "phase of every radiation mode and heading, one file per frequency in a .pvd collection"},
             hydra::entry<VtkWriter>({.format = "vtk", .needs_panel_fields = true}))
