#include "gvins/common/io/camera_file.h"

#include <filesystem>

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

ReadResult<ImageFrame> readCameraFile(const std::string& path, const CameraReadOptions& options) {
  const fs::path dir = options.image_dir.empty() ? fs::path(path).parent_path() / "cam0" : fs::path(options.image_dir);
  ReadResult<ImageFrame> out;
  io_detail::TextTableReader reader(path);
  SowUnwrapper unwrapper(options.week);
  io_detail::TimeOrderCheck order;
  while (reader.next()) {
    reader.requireColumns({2}, "2");
    const double sow = reader.sow();
    const std::string_view name = reader.field(1);
    checkName(reader, name);
    const TimeNs t = unwrapper.toTime(sow);
    if (!order.accept(reader, t, {sow}, std::string(name), out.report)) continue;
    ImageFrame f;
    f.t = t;
    f.path = (dir / std::string(name)).string();
    if (options.check_files && !fs::is_regular_file(f.path)) {
      reader.fail("image", "file not found: " + f.path);
    }
    out.records.push_back(std::move(f));
  }
  return out;
}

std::string imageFileName(TimeNs t) { return io_detail::formatSow(t) + ".png"; }

void writeCameraFile(const std::string& path, const std::vector<ImageFrame>& frames) {
  io_detail::TextFileWriter w(path);
  w.write("# cam0.txt: camera time (exposed at IMU time SOW + td), image file in cam0/\n# SOW(s) image\n");
  for (const ImageFrame& f : frames) {
    const std::string name = f.path.empty() ? imageFileName(f.t) : fs::path(f.path).filename().string();
    if (name.empty() || name.find_first_of(" \t\r\n#") != std::string::npos || name.front() == '-') {
      throw InputError(path, 0, "image", "cannot write file name '" + name + "' (empty, white space, '#' or '-')");
    }
    w.printf("%s %s\n", io_detail::formatSow(f.t).c_str(), name.c_str());
  }
  w.close();
}

}  // namespace gvins
