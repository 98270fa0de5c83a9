#include "gvins/tools/pose_pair_spill.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <string>

#include "gvins/common/error.h"

namespace gvins::tools {

namespace {
// One pose as its bytes: the time, then p (x, y, z), then q (x, y, z, w).
constexpr std::size_t kPoseValues = 7;
struct PoseRecord {
  TimeNs t;
  std::array<double, kPoseValues> v;
};

PoseRecord toRecord(const StampedPose& p) {
  return {p.t, {p.p.x(), p.p.y(), p.p.z(), p.q.x(), p.q.y(), p.q.z(), p.q.w()}};
}

StampedPose fromRecord(const PoseRecord& r) {
  StampedPose p;
  p.t = r.t;
  p.p = Eigen::Vector3d(r.v[0], r.v[1], r.v[2]);
  p.q = Eigen::Quaterniond(r.v[6], r.v[3], r.v[4], r.v[5]);  // (w, x, y, z): the stored coefficients, not normalized
  return p;
}

[[noreturn]] void fail(const char* what) {
  throw InputError("temporary file of the trajectory's pose pairs", 0, "", std::string(what) + ": " +
                                                                           std::strerror(errno));
}
}  // namespace

PosePairSpill::PosePairSpill() : file_(std::tmpfile()) {
  if (file_ == nullptr) fail("cannot create it (TMPDIR)");
}

PosePairSpill::~PosePairSpill() { std::fclose(file_); }

void PosePairSpill::add(const StampedPose& truth, const StampedPose& est) {
  const std::array<PoseRecord, 2> r{toRecord(truth), toRecord(est)};
  if (std::fwrite(r.data(), sizeof(PoseRecord), r.size(), file_) != r.size()) fail("cannot write it");
  ++n_;
}

void PosePairSpill::forEach(const std::function<void(const StampedPose& truth, const StampedPose& est)>& visit) const {
  if (std::fflush(file_) != 0 || std::fseek(file_, 0, SEEK_SET) != 0) fail("cannot read it back");
  std::array<PoseRecord, 2> r;
  for (std::size_t i = 0; i < n_; ++i) {
    if (std::fread(r.data(), sizeof(PoseRecord), r.size(), file_) != r.size()) fail("cannot read it back");
    visit(fromRecord(r[0]), fromRecord(r[1]));
  }
  if (std::fseek(file_, 0, SEEK_END) != 0) fail("cannot append to it");
}

}  // namespace gvins::tools
