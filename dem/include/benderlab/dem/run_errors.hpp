#pragma once
// Why a run stopped early. Both carry the step and the sphere so a user can find the cause.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace benderlab::dem {

// A position, velocity or force became non-finite.
class InstabilityError : public std::runtime_error {
public:
  InstabilityError(const std::string& message, std::uint64_t step, std::uint32_t sphere)
      : std::runtime_error(message), step_(step), sphere_(sphere) {}
  std::uint64_t step() const { return step_; }
  std::uint32_t sphere() const { return sphere_; }

private:
  std::uint64_t step_;
  std::uint32_t sphere_;
};

} // namespace benderlab::dem
