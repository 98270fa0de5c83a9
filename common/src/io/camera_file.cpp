#include "gvins/common/io/camera_file.h"

#include <filesystem>
#include <utility>

#include "gvins/common/error.h"
#include "text_table.h"

namespace gvins {

namespace fs = std::filesystem;

namespace {
void checkName(const io_detail::TextTableReader& reader, std::string_view name) {
  const fs::path p{std::string(name)};
  if (name.front() == '-') reader.fail("image", "file name must not start with '-', got '" + p.string() + "'");
  if (p.is_absolute()) reader.fail("image", "file name must be relative to the image folder, got '" + p.string() + "'");
  for (const fs::path& part : p) {
    if (part == "..") reader.fail("image", "file name must not contain '..', got '" + p.string() + "'");
  }
}
}  // namespace

struct CameraFileReader::Impl {
  Impl(const std::string& path, const CameraReadOptions& options)
      : dir(options.image_dir.empty() ? fs::path(path).parent_path() / "cam0" : fs::path(options.image_dir)),
        check_files(options.check_files),
        reader(path),
        unwrapper(options.week) {}
  fs::path dir;
  bool check_files;
  io_detail::TextTableReader reader;
  SowUnwrapper unwrapper;
  io_detail::TimeOrderCheck order;
  ReadReport report;
};

CameraFileReader::CameraFileReader(const std::string& path, const CameraReadOptions& options) {
  io_detail::checkWeekOption(path, options.week);
  impl_ = std::make_unique<Impl>(path, options);
}

CameraFileReader::~CameraFileReader() = default;

std::optional<ImageFrame> CameraFileReader::next() {
  io_detail::TextTableReader& reader = impl_->reader;
  while (reader.next()) {
    reader.requireColumns({2}, "2");
    const double sow = reader.sow();
    const std::string_view name = reader.field(1);
    checkName(reader, name);
    const TimeNs t = impl_->unwrapper.toTime(sow);
    if (!impl_->order.accept(reader, t, {sow}, std::string(name), impl_->report)) continue;
    ImageFrame f;
    f.t = t;
    f.path = (impl_->dir / std::string(name)).string();
    if (impl_->check_files && !fs::is_regular_file(f.path)) {
      reader.fail("image", "file not found: " + f.path);
    }
    return f;
  }
  return std::nullopt;
}

const ReadReport& CameraFileReader::report() const { return impl_->report; }

ReadResult<ImageFrame> readCameraFile(const std::string& path, const CameraReadOptions& options) {
  CameraFileReader reader(path, options);
  return readAllRecords(reader);
}

std::string imageFileName(TimeNs t) { return io_detail::formatSow(t) + ".png"; }

std::string cameraFileHeader() {
  return "# cam0.txt: camera time (exposed at IMU time SOW + td), image file in cam0/\n# SOW(s) image\n";
}

std::string formatCameraLine(const ImageFrame& f, const std::string& path) {
  const std::string name = f.path.empty() ? imageFileName(f.t) : fs::path(f.path).filename().string();
  if (name.empty() || name.find_first_of(" \t\r\n#") != std::string::npos || name.front() == '-') {
    throw InputError(path, 0, "image", "cannot write file name '" + name + "' (empty, white space, '#' or '-')");
  }
  return io_detail::formatSow(f.t) + " " + name + "\n";
}

void writeCameraFile(const std::string& path, const std::vector<ImageFrame>& frames) {
  io_detail::TextFileWriter w(path);
  w.write(cameraFileHeader());
  for (const ImageFrame& f : frames) w.write(formatCameraLine(f, path));
  w.close();
}

}  // namespace gvins
