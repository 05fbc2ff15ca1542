#include "sim/instance.hpp"

#include <cmath>
#include <random>
#include <sstream>

namespace gaitopt::sim {
namespace {

// The suite's fixed seed: changing it changes every instance.
constexpr std::uint64_t kSuiteSeed = 0x7472697065645355ULL;  // "tripedSU"

// Steele, Lea, Flood (2014), "Fast splittable pseudorandom number generators": splitmix64.
std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform number in [0, 1) from the top 53 bits (std::uniform_real_distribution's output is
// implementation-defined; this is not).
double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// nominal * a factor uniform in [1 - spread, 1 + spread].
double Scaled(std::mt19937_64& rng, double nominal, double spread) {
  return nominal * (1.0 + spread * (2.0 * Uniform01(rng) - 1.0));
}

std::optional<std::string> CheckRange(const char* name, double value, double hi) {
  if (std::isfinite(value) && value >= 0 && value <= hi) return std::nullopt;
  std::ostringstream out;
  out << name << " = " << value << " is out of range: expected [0, " << hi << "]";
  return out.str();
}

}  // namespace

std::optional<std::string> InstanceRanges::Validate() const {
  const struct {
    const char* name;
    double value, hi;
  } checks[] = {{"friction_spread", friction_spread, 0.9},  {"slip_spread", slip_spread, 0.9},
                {"mass_spread", mass_spread, 0.5},          {"servo_spread", servo_spread, 0.5},
                {"filter_spread", filter_spread, 0.9},      {"max_slope", max_slope, 0.26},
                {"max_joint_offset", max_joint_offset, 0.1}};
  for (const auto& c : checks)
    if (auto problem = CheckRange(c.name, c.value, c.hi)) return problem;
  return std::nullopt;
}

RobotSpec DrawInstance(std::int64_t instance, const RobotSpec& nominal,
                       const InstanceRanges& ranges) {
  if (instance == 0) return nominal;
  std::mt19937_64 rng(SplitMix64(kSuiteSeed ^ static_cast<std::uint64_t>(instance)));
  RobotSpec r = nominal;
  r.friction = Scaled(rng, nominal.friction, ranges.friction_spread);
  r.contact_slip = Scaled(rng, nominal.contact_slip, ranges.slip_spread);
  for (double RobotSpec::*mass :
       {&RobotSpec::body_mass, &RobotSpec::mount_mass, &RobotSpec::link1_mass,
        &RobotSpec::link2_mass, &RobotSpec::link3_mass, &RobotSpec::foot_mass}) {
    r.*mass = Scaled(rng, nominal.*mass, ranges.mass_spread);
  }
  r.servo_max_torque = Scaled(rng, nominal.servo_max_torque, ranges.servo_spread);
  r.servo_max_speed = Scaled(rng, nominal.servo_max_speed, ranges.servo_spread);
  r.velocity_filter_time_constant =
      Scaled(rng, nominal.velocity_filter_time_constant, ranges.filter_spread);
  // Uniform over the disc of tilt vectors of radius max_slope: magnitude max * sqrt(u).
  r.ground_slope = ranges.max_slope * std::sqrt(Uniform01(rng));
  r.ground_slope_direction = 2 * M_PI * Uniform01(rng);
  for (double& offset : r.joint_zero_offset)
    offset = ranges.max_joint_offset * (2.0 * Uniform01(rng) - 1.0);
  return r;
}

}  // namespace gaitopt::sim
