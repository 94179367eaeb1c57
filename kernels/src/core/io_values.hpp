// Field checks of a loaded state or trace file (io.cpp). The checksum only
// proves that the bytes are the ones written; these checks refuse a file
// whose values no run could have written (NaN, a negative mass, a group bit
// with no name), so a bad artefact stops at the reader, not deep in a step.
#pragma once
#include <string>

#include "bpm/core/io.hpp"

namespace bpm {

// Throw naming the file, the field, the item, the value and the allowed
// range: InputError when reading (the file is corrupt), SimulationError when
// writing (the run gave a value no file may hold; save_state and save_traces
// check before they write, so a NaN is never saved with exit 0). A writer
// checks the values a run integrates: positions, velocities, contact
// histories and trace samples.
enum class ValueCheck { kReading, kWriting };
void check_state_values(const std::string& path, const Model& m,
                        ValueCheck mode = ValueCheck::kReading);
void check_trace_values(const std::string& path, const Traces& t,
                        ValueCheck mode = ValueCheck::kReading);

// Header counts that the payload cannot hold (each count times the bytes of
// one item) are refused before any array is sized by them.
void check_counts_fit(const std::string& path, std::uint64_t count_a, std::size_t bytes_a,
                      std::uint64_t count_b, std::size_t bytes_b, std::size_t payload);

}  // namespace bpm
