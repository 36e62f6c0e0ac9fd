#pragma once
// Reader for the joint CSV format of ../shared/data/README.md: a header row,
// `t`, the 15 flexion joints in degrees, optional `trial`, `motion`, `subject`
// columns and extra columns that are ignored. Any folder of such files works.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace glovebridge::sim {

inline constexpr int kJointColumns = 15;
using JointVector = std::array<double, kJointColumns>;

// Carries "FILE:LINE: column NAME: reason" so the user can find the bad cell.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Trial {
  int number = 1;      // the `trial` column, or 1, 2, ... when time restarts
  std::string motion;  // the `motion` label of its rows ("" when unlabelled)
  int first_line = 0;  // line of its first row in the file, for messages
  std::vector<double> t;
  std::vector<JointVector> joints;
};

struct Recording {
  std::string path;
  std::string subject;  // `subject` column, else the S<k> file prefix, else ""
  std::vector<Trial> trials;
};

Recording read_joint_csv(const std::string& path);
Recording parse_joint_csv(const std::string& text, const std::string& path);
// Every *.csv directly in `dir`, in name order; a file path is read on its own.
std::vector<Recording> read_recordings(const std::string& path);
// "S3" from ".../S3_scissors.csv"; "" when the name has no such prefix.
std::string subject_from_path(const std::string& path);

}  // namespace glovebridge::sim
