#pragma once
// A ring-filter training set on disk: DIR/samples.csv (sample, file, sequence, width, height,
// t_start_s, t_end_s, then the ground truth at the window's mid time: visible, the ring pose in the
// camera tx_m..qz, the ring's image ellipse, empty where there is none) and the files it names
// (DIR/samples/SEQUENCE/NNNNNN.npy), each a float32 array of shape (3, height, width): the event
// histogram, the 0/1 ring label, the 0/1 marker label (older sets: (2, ...) without markers).
// NumPy-readable, so users can inspect or extend it; files are named per sequence so shards built
// apart never collide.
#include <filesystem>
#include <vector>

#include <Eigen/Geometry>

#include "leo/detect/conic.h"
#include "leo/detect/ring_filter.h"

namespace leo::detect {

// The ring's ground truth for a sample (what samples.csv carries besides the file).
struct SampleTruth {
  bool visible = false;
  Eigen::Vector3d t_m = Eigen::Vector3d::Zero();          // cam_from_ring translation
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // cam_from_ring rotation
  bool ellipse_valid = false;
  Ellipse ellipse;  // the ring's centre line in the image
};

struct TrainingSampleInfo {
  std::string file;  // relative to the dataset folder
  std::string sequence;
  double t_start_s = 0.0, t_end_s = 0.0;
  SampleTruth truth;
};

// The file a sequence's index-th sample goes to, relative to the dataset folder.
std::string trainingSampleFile(const std::string& sequence, int index);
void writeTrainingSample(const std::filesystem::path& dir, const std::string& file, const TrainingSample& sample);
// The index file (DIR/samples.csv, or a partial index of the same form).
void writeTrainingIndex(const std::filesystem::path& csv, const std::vector<TrainingSampleInfo>& infos, int width, int height);
// Throws InputError naming the file and line for anything malformed.
std::vector<TrainingSampleInfo> readTrainingIndex(const std::filesystem::path& csv, int* width, int* height);
std::vector<TrainingSample> readTrainingSet(const std::filesystem::path& dir);
// One sample file of a set whose index says width × height (its sequence left empty).
TrainingSample readTrainingSample(const std::filesystem::path& file, int width, int height);
// Several sets as one (e.g. the listed sequences and a randomised build): their samples in the
// order given. Throws InputError if two hold a sequence of the same name, since training splits
// by sequence name and would otherwise merge them (the same folder given twice, for one).
std::vector<TrainingSample> readTrainingSets(const std::vector<std::filesystem::path>& dirs);

}  // namespace leo::detect
