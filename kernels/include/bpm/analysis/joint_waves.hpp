// Waves across a joint: extraction of the input, reflected and transmitted
// waves from probe records, their spectra, and the linear-interface lattice
// that verifies the extraction and the DDT fit (Resende et al. 2010, Sect. 4;
// docs/paper.md).
//
// Extraction, from a run with the joint and a reference run without it (same
// model, same load, same probes):
//   input       = section-average vy at the bottom section of the joint run
//                 (vx for an S wave: traces with meta "polarization": "S");
//   transmitted = section-average vy at the section above the joint;
//   reflected   = (joint run - reference run) at the section below the joint.
//                 Below the joint the two runs differ only by the scattered
//                 field, whose first arrival is the reflected wave.
// Each record is cut to a window of the same length, starting window_pre
// before its expected arrival: the input's peak time plus the travel time
// (path / c_p) from the input section (via the joint for the reflected wave).
// Every window gets the same Tukey taper (5 %, Sect. 4) and the same zero
// padding, so the spectra share one frequency grid. Spectra are referred to
// absolute time (multiplied by exp(-i w t_start)), so the phase of a ratio of
// two spectra is their full delay.
// The next arrival at each section is computed from the same travel times
// (the reflection's return to the bottom section, the reflection's echo off
// the rigid bottom strip); a window reaching it is refused, or a warning
// with allow_window_overlap. The weak echo
// of the absorbing top strip inside the transmitted window is a note.
#pragma once
#include <complex>
#include <string>
#include <vector>

#include "bpm/core/io.hpp"
#include "bpm/build/lattice.hpp"

namespace bpm {

struct JointWaveParams {
  std::size_t input_section, reflected_section, transmitted_section;
  double joint_height;   // m above the specimen bottom
  double c_p;            // m/s, for the travel times (c_s for an S wave)
  double window_pre;     // s, window start before the expected arrival (peak)
  double window_length;  // s, the same for every record
  double taper;          // 1, Tukey tapered fraction (0.05)
  int pad_factor;        // FFT length: next power of 2 >= pad_factor * window samples
  double f_max;          // Hz, highest frequency written
  bool shear = false;    // the speed is c_s ("c_s_m_s"): the traces must be of an S wave
  // A window reaching the next arrival is refused unless this is set; then it
  // is a warning in the diagnostics (a specimen too short for its wavelength).
  bool allow_window_overlap = false;
  static JointWaveParams from_json(const json& j);  // keys of the "joint" mode
};

struct JointWaves {
  // probe heights actually used (m above the bottom), and the joint's
  double h_input = 0, h_reflected = 0, h_transmitted = 0, h_joint = 0;
  double c_p = 0;
  bool shear = false;  // an S wave's records (vx): "polarization": "S" in the JSON
  double input_peak_time = 0;                                 // s
  double t_input = 0, t_reflected = 0, t_transmitted = 0;     // s, window starts
  double dt = 0;                                              // s, sampling
  std::vector<double> frequency;                              // Hz
  // spectra of the windowed records (absolute-time phase)
  std::vector<std::complex<double>> input, reflected, transmitted;
  // the reference run at the transmitted and at the reflected section
  std::vector<std::complex<double>> reference_transmitted, incident_at_reflected;
  // windowed series, sample n at t_<record> + n dt
  std::vector<double> input_wave, reflected_wave, transmitted_wave;
  json diagnostics = json::object();  // arrivals, window margins, warnings
};

JointWaves extract_joint_waves(const Traces& joint, const Traces& reference,
                               const JointWaveParams& p);
json to_json(const JointWaves& w);
JointWaves joint_waves_from_json(const json& j);

// Linear interface in a rectangular lattice. Two chains of springs k_rock
// with one spring replaced by k_joint: the spring's own length belongs to the
// continuum (an intact row has compliance 1/k_rock), so the displacement
// discontinuity the DDT sees is F (1/k_joint - 1/k_rock), and per column of
// width s = 2r and thickness t
//   K = 1 / ((1/k_joint - 1/k_rock) s t).
// The exact discrete transmission of a 1D chain with one replaced spring is
//   |T|^2 = 1 / (1 + tan^2(qa/2) (k/k_j - 1)^2),  sin(qa/2) = (w/2) sqrt(m/k),
// which is the DDT with this K times cos(qa/2): within 4e-4 of it up to
// 33 kHz for the paper's rectangular lattice. The issue's k_joint / (s t)
// ignores that the replaced spring had a compliance of its own; it is the
// limit k_joint << k_rock and is 7.3 % below K at K = 3 omega Z (15 kHz, paper's
// rectangular lattice).
double interface_specific_stiffness(double k_joint, double k_rock, double spacing);
double joint_spring_for_stiffness(double K, double k_rock, double spacing);

struct LinearInterface {
  double joint_height = 0;  // m above the bottom, midway between two rows
  double k_joint = 0;       // N/m
  double K = 0;             // Pa/m, interface_specific_stiffness
  double K_issue = 0;       // Pa/m, k_joint / (2 r t)
  std::size_t contacts = 0; // springs replaced
};

// Builds a rectangular lattice and puts the balls above the row boundary
// nearest to joint_height in group "above", the others in "below". Law 1 is
// LinearBondedLaw{k_joint, ks_rock * k_joint / kn_rock, friction, strengths
// of the rock}; a PairRule {above, below} -> 1 gives it to new contacts and
// the existing springs across the row are switched to it.
Model build_linear_interface_lattice(const LatticeParams& lp, double k_joint,
                                     double joint_height, LinearInterface* info);

}  // namespace bpm
