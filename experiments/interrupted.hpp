// How every runner reports that it was asked to stop.
#pragma once

#include <stdexcept>
#include <string>

namespace gaitopt::experiments {

// A request to stop (a signal, a user's cancel) ended the work early. What was finished is
// recorded; nothing is half-written. The message says how much and how to resume.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string& message, long recorded, long total)
      : std::runtime_error(message), recorded_(recorded), total_(total) {}
  // Runs recorded (earlier sessions included) and runs of the whole campaign.
  long Recorded() const { return recorded_; }
  long Total() const { return total_; }

 private:
  long recorded_, total_;
};

}  // namespace gaitopt::experiments
