#pragma once
// A "shot" is one acquisition: transmitter and receiver channels recorded together. Most scopes
// write it as one file; Tektronix TDS/TBS scopes write one file per channel (FnnnnCH1.CSV,
// FnnnnCH2.CSV), which these functions put back together.
#include "benderlab/signal/io/read_options.hpp"
#include "benderlab/signal/trace.hpp"

#include <filesystem>
#include <vector>

namespace benderlab::signal::io {

// Groups files into shots: Tektronix per-channel files FnnnnCHk.CSV (any case) in the same folder
// with the same nnnn form one shot, ordered by k; every other file is a shot of its own. Shots keep
// the order in which their first file appears in `files`.
std::vector<std::vector<std::filesystem::path>>
group_shots(std::vector<std::filesystem::path> files);

// Reads one shot: the channels of all files, in file order, on one time base. The files must
// agree on sample interval, length and start time; options.min_channels applies to the merged
// shot. SourceInfo::file is the first file.
Trace read_shot(const std::vector<std::filesystem::path>& files, const ReadOptions& options = {});

} // namespace benderlab::signal::io
