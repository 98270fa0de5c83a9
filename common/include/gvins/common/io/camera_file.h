#pragma once
/// `cam0.txt` + `cam0/` (DESIGN §4): one frame per line,
///   SOW (s, camera time; exposed at IMU time SOW + td), image file name   — 2 columns,
/// the images (8-bit grayscale PNG) in the folder cam0/ beside cam0.txt. The readers do not load pixels:
/// ImageFrame::path is set and ImageFrame::image left empty; decoding PNG is the consumer's job (the
/// estimator uses OpenCV, which gvins_common must not depend on).
///
/// Reading policy (errors throw InputError "file:line: field: message"; warnings go to the ReadReport):
/// - error: malformed SOW, NaN/Inf, column count not 2 (file names cannot contain white space or `#`),
///   SOW outside [0, 604800), a bad file name (absolute, a `..` component, or starting with `-` — a mangled
///   number or an option to a shell tool), time going backwards or jumping ahead by more than a day, the same timestamp twice with another name,
///   and (with check_files) an image file that does not exist;
/// - warning + skip: a line identical to the previous one (read_warning::kDuplicateLine).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/io/read_result.h"
#include "gvins/common/measurements.h"

namespace gvins {

/// Options of readCameraFile.
struct CameraReadOptions {
  int week = 0;             ///< GPS week of the first frame (SOW is unwrapped from it; 0 if unknown), [0, 10000]
  std::string image_dir;    ///< folder of the images; empty: "cam0" beside the cam0.txt file
  bool check_files = false; ///< throw InputError if an image file does not exist
};

/// Reads a cam0.txt file one frame at a time (readCameraFile is a loop over it: one parser, the same frames and
/// warnings), so that a long frame list never sits in memory whole (doc/memory.md). Errors throw from the
/// constructor or from next().
class CameraFileReader {
 public:
  /// Opens `path`. Throws InputError.
  explicit CameraFileReader(const std::string& path, const CameraReadOptions& options = {});
  ~CameraFileReader();
  CameraFileReader(const CameraFileReader&) = delete;
  CameraFileReader& operator=(const CameraFileReader&) = delete;

  /// The next accepted frame (duplicates skipped with a warning), nullopt at the end. Throws InputError.
  std::optional<ImageFrame> next();
  /// Warnings of the lines read so far.
  const ReadReport& report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads a cam0.txt file; ImageFrame::path = image_dir / name. Throws InputError (see the policy above).
ReadResult<ImageFrame> readCameraFile(const std::string& path, const CameraReadOptions& options = {});

/// Name of an image file for a frame at time t, used when a frame has no path: SOW with 9 decimals, ".png"
/// (e.g. "357473.050000000.png"); unique within a week.
std::string imageFileName(TimeNs t);

/// Writes cam0.txt: SOW with 9 decimals and, per frame, the file name of ImageFrame::path (its last
/// component), or imageFileName(t) if the path is empty. Does not write pixels. I/O failure throws InputError.
void writeCameraFile(const std::string& path, const std::vector<ImageFrame>& frames);

/// writeCameraFile's parts, for a writer that gets one frame at a time (sim::DatasetWriter): the header lines, and
/// one frame's line (with its newline). formatCameraLine throws InputError naming `path` for a file name
/// writeCameraFile refuses.
std::string cameraFileHeader();
std::string formatCameraLine(const ImageFrame& frame, const std::string& path);

}  // namespace gvins
