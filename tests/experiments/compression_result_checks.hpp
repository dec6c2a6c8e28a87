#pragma once
// Bit-for-bit comparisons of compression runs (records, milestones, fits), for the tests that
// check that a run split in parts, or started from a prepared specimen, is the whole run.
#include <catch2/catch.hpp>

#include "benderlab/experiments/compression_run.hpp"

namespace benderlab::test {

inline void require_same_record(const experiments::CompressionRecord& a, const experiments::CompressionRecord& b) {
  CHECK(a.stage == b.stage);
  CHECK(a.step == b.step);
  CHECK(a.time_s == b.time_s);
  CHECK(a.void_ratio == b.void_ratio);
  CHECK(a.top_stress_pa == b.top_stress_pa);
  CHECK(a.bottom_stress_pa == b.bottom_stress_pa);
  CHECK(a.horizontal_stress_pa == b.horizontal_stress_pa);
  CHECK(a.average_stress_zz_pa == b.average_stress_zz_pa);
  CHECK(a.average_stress_xx_pa == b.average_stress_xx_pa);
  CHECK(a.mechanical_per_rod == b.mechanical_per_rod);
  CHECK(a.long_range_per_rod == b.long_range_per_rod);
  CHECK(a.edge_to_face_contacts == b.edge_to_face_contacts);
  CHECK(a.kinetic_j == b.kinetic_j);
  CHECK(a.elastic_j == b.elastic_j);
}

inline void require_same_result(const experiments::CompressionResult& a, const experiments::CompressionResult& b) {
  CHECK_FALSE(b.interrupted);
  REQUIRE(a.records.size() == b.records.size());
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    INFO("record " << k);
    require_same_record(a.records[k], b.records[k]);
  }
  REQUIRE(a.milestones.size() == b.milestones.size());
  for (std::size_t k = 0; k < a.milestones.size(); ++k) {
    CHECK(a.milestones[k].name == b.milestones[k].name);
    CHECK(a.milestones[k].record == b.milestones[k].record);
  }
  REQUIRE(a.fits.size() == b.fits.size());
  for (std::size_t k = 0; k < a.fits.size(); ++k) {
    CHECK(a.fits[k].index == b.fits[k].index);
    CHECK(a.fits[k].points == b.fits[k].points);
  }
  CHECK(a.initial_void_ratio == b.initial_void_ratio);
  CHECK(a.notes == b.notes);
}

} // namespace benderlab::test
