// Artefact I/O. JSON carries parameters and results; versioned binary files
// carry particle states (BPMSTATE) and wave traces (BPMTRACE).
//
// Binary layout, little-endian, both formats:
//   header (48 bytes): magic[8], u32 version, u32 header_bytes,
//                      u64 count_a, u64 count_b, u64 payload_bytes,
//                      u64 checksum (FNV-1a 64 of the payload)
//   payload: u64 length + JSON text (metadata), then the arrays.
// State: count_a = particles, count_b = contacts; arrays x y theta vx vy omega
//   radius mass inertia (f64), groups id (u32), then contacts i j (u32),
//   shear_force (f64), bonded law (u8), then, only when one of the model's
//   laws carries a bond (bpm/laws/contact.hpp), the kBondSlots bond arrays
//   (f64 each), then, only for an x-periodic model (metadata "periodic_x":
//   x0_m, width_m), the contacts' x images (i8). Integrator masses are not stored:
//   a loaded model has its physical inertia.
// Trace: count_a = channels, count_b = samples; data f64 [channel][sample].
// Every file is written to a temporary name and renamed, so a failed run
// leaves no partial artefact.
#pragma once
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "bpm/core/model.hpp"

namespace bpm {

inline constexpr std::uint32_t kStateVersion = 1;
inline constexpr std::uint32_t kTraceVersion = 1;

void save_state(const std::string& path, const Model& m);
Model load_state(const std::string& path);  // throws InputError with the reason

struct Traces {
  std::vector<std::string> names;  // one per channel
  double t0 = 0.0;                 // s, time of sample 0
  double dt = 0.0;                 // s, sample interval
  json meta = json::object();      // e.g. section heights, probe ids
  std::vector<std::vector<double>> data;  // [channel][sample]

  std::size_t samples() const { return data.empty() ? 0 : data.front().size(); }
  const std::vector<double>& channel(const std::string& name) const;
};

void save_traces(const std::string& path, const Traces& t);
Traces load_traces(const std::string& path);

// Writes bytes to `path` through a temporary file and a rename.
void write_file_atomically(const std::string& path, const std::string& bytes);
void write_json_atomically(const std::string& path, const json& j);

// Runs `write`, which writes the files `paths` one after another; if it
// throws, every one of them is removed: a run leaves all its outputs or none
// (a report that fails after its state was written takes the state back).
template <class Write>
void all_or_none(std::initializer_list<const std::string*> paths, Write&& write) {
  try {
    write();
  } catch (...) {
    std::error_code ec;
    for (const auto* path : paths)
      if (!path->empty()) std::filesystem::remove(*path, ec);
    throw;
  }
}

std::uint64_t fnv1a64(const void* data, std::size_t n);

}  // namespace bpm
