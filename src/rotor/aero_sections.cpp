#include "rotor/aero_sections.hpp"

#include <algorithm>
#include <cmath>

namespace colibri {

AeroSections::AeroSections(const AeroSpec& spec,
                           std::vector<std::shared_ptr<const AirfoilTable>>& airfoils)
    : spec_(spec) {
  std::vector<std::string> files;
  std::vector<const AirfoilTable*> loaded;
  for (const AeroSectionSpec& sec : spec.sections) {
    size_t i = 0;
    while (i < files.size() && files[i] != sec.airfoil) ++i;
    if (i == files.size()) {
      airfoils.push_back(load_airfoil(sec.airfoil));
      files.push_back(sec.airfoil);
      loaded.push_back(airfoils.back().get());
    }
    tables_.push_back(loaded[i]);
  }
}

AeroSection AeroSections::at(double s) const {
  const std::vector<AeroSectionSpec>& secs = spec_.sections;
  AeroSection out;
  if (secs.size() == 1) {
    out.chord = secs[0].chord;
    out.ac_offset = secs[0].ac_offset;
    out.airfoil = tables_[0];
    return out;
  }
  size_t i = 0;
  while (i + 2 < secs.size() && s > secs[i + 1].r) ++i;
  const double t = std::clamp((s - secs[i].r) / (secs[i + 1].r - secs[i].r), 0.0, 1.0);
  out.chord = (1.0 - t) * secs[i].chord + t * secs[i + 1].chord;
  out.ac_offset = (1.0 - t) * secs[i].ac_offset + t * secs[i + 1].ac_offset;
  out.airfoil = tables_[i];
  if (tables_[i + 1] != tables_[i]) {
    out.airfoil_outboard = tables_[i + 1];
    out.blend = t;
  }
  return out;
}

double AeroSections::mean_chord() const {
  double chord = 0.0;
  for (const AeroSectionSpec& sec : spec_.sections) chord += sec.chord / spec_.sections.size();
  return chord;
}

double hover_inflow_ratio(double sa, double theta) {
  return sa / 16.0 * (std::sqrt(1.0 + 32.0 * theta / (3.0 * sa)) - 1.0);
}

}  // namespace colibri
