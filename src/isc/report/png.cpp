#include "isc/report/png.h"

#include <png.h>

#include <cstring>
#include <fstream>

#include "isc/core/atomic_file.h"
#include "isc/core/exceptions.h"

namespace isc {

void write_png(const std::string& path, const cv::Mat& image) {
  if (image.empty()) throw InvalidInput(path + ": cannot write an empty image");
  if (image.dims != 2 || image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
    throw InvalidInput(path + ": can only write 8-bit grey, BGR or BGRA images as PNG");
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.cols);
  png.height = static_cast<png_uint_32>(image.rows);
  png.format = image.channels() == 1 ? PNG_FORMAT_GRAY : image.channels() == 3 ? PNG_FORMAT_BGR : PNG_FORMAT_BGRA;
  AtomicFile file(path);
  const int ok = png_image_write_to_file(&png, file.temp_path().c_str(), /*convert_to_8bit=*/0, image.data,
                                         static_cast<png_int_32>(image.step[0]), /*colormap=*/nullptr);
  const std::string message = png.message;
  png_image_free(&png);
  if (!ok) throw IoError(path + ": cannot write image" + (message.empty() ? "" : " (" + message + ")"));
  file.commit();
}

cv::Mat read_png(const std::string& path) {
  if (!std::ifstream(path, std::ios::binary)) throw IoError(path + ": cannot open image file");
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InvalidInput(path + ": not a readable PNG file" + (message.empty() ? "" : " (" + message + ")"));
  }
  const bool colour = (png.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = alpha ? PNG_FORMAT_BGRA : colour ? PNG_FORMAT_BGR : PNG_FORMAT_GRAY;
  cv::Mat image(static_cast<int>(png.height), static_cast<int>(png.width),
                alpha    ? CV_8UC4
                : colour ? CV_8UC3
                         : CV_8UC1);
  const int ok = png_image_finish_read(&png, /*background=*/nullptr, image.data, static_cast<png_int_32>(image.step[0]),
                                       /*colormap=*/nullptr);
  const std::string message = png.message;
  png_image_free(&png);
  if (!ok) throw InvalidInput(path + ": not a readable PNG file" + (message.empty() ? "" : " (" + message + ")"));
  return image;
}

}  // namespace isc
