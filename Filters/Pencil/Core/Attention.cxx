// SPDX-License-Identifier: BSD-3-Clause
#include "Attention.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <future>
#include <map>
#include <memory>
#include <mutex>

#ifndef ACCENTPENCIL_OPENCV_DATA_DIR
#define ACCENTPENCIL_OPENCV_DATA_DIR "/usr/share/opencv4"
#endif

namespace accentpencil
{
namespace core
{
namespace
{

/// One detector run: a cascade file, what it finds, and whether to run it mirrored too
/// (OpenCV's profile cascades find faces turned one way only).
struct DetectorSpec
{
  const char* File;
  const char* Kind;
  bool Mirrored;
};

/**
 * Loaded cascades, kept for the life of the process: parsing a cascade's XML costs more
 * than a detection. detectMultiScale is not documented as thread-safe on one object, so
 * each cascade has its own lock.
 */
struct CachedCascade
{
  cv::CascadeClassifier Classifier;
  std::mutex Lock;
};

std::shared_ptr<CachedCascade> LoadCascade(const std::string& path)
{
  static std::mutex cacheLock;
  static std::map<std::string, std::shared_ptr<CachedCascade>> cache;
  std::lock_guard<std::mutex> guard(cacheLock);
  auto found = cache.find(path);
  if (found != cache.end())
  {
    return found->second;
  }
  std::shared_ptr<CachedCascade> cascade;
  if (std::ifstream(path).good())
  {
    cascade = std::make_shared<CachedCascade>();
    try
    {
      if (!cascade->Classifier.load(path))
      {
        cascade.reset();
      }
    }
    catch (const cv::Exception&)
    {
      cascade.reset();
    }
  }
  cache[path] = cascade; // a missing file is remembered too
  return cascade;
}

} // namespace

std::string DefaultCascadeDirectory()
{
  return ACCENTPENCIL_OPENCV_DATA_DIR;
}

cv::Mat CenterPrior(const cv::Size& size, double sigmaFraction)
{
  cv::Mat prior(size, CV_32F);
  const double sx = std::max(1e-6, sigmaFraction * size.width);
  const double sy = std::max(1e-6, sigmaFraction * size.height);
  const double cx = 0.5 * (size.width - 1), cy = 0.5 * (size.height - 1);
  std::vector<float> gx(size.width);
  for (int i = 0; i < size.width; ++i)
  {
    gx[i] = static_cast<float>(std::exp(-0.5 * (i - cx) * (i - cx) / (sx * sx)));
  }
  for (int j = 0; j < size.height; ++j)
  {
    const float gy = static_cast<float>(std::exp(-0.5 * (j - cy) * (j - cy) / (sy * sy)));
    float* row = prior.ptr<float>(j);
    for (int i = 0; i < size.width; ++i)
    {
      row[i] = gx[i] * gy;
    }
  }
  return prior;
}

std::vector<FaceDetection> DetectFaces(
  const cv::Mat& image, const FaceParameters& p, std::vector<std::string>& warnings)
{
  std::vector<DetectorSpec> specs;
  if (p.HumanFaces)
  {
    // LBP cascades: on a 320-pixel photo about 20 ms (frontal) and 17 ms (profile)
    // against 51 and 82 ms for Debian's Haar ones; the fixation CC was 0.409 with either
    // frontal cascade. (The "improved" LBP frontal cascade missed astronaut.png at 256.)
    specs.push_back({ "lbpcascades/lbpcascade_frontalface.xml", "frontal", false });
    specs.push_back({ "lbpcascades/lbpcascade_profileface.xml", "profile", true });
  }
  if (p.CatFaces)
  {
    specs.push_back({ "lbpcascades/lbpcascade_frontalcatface.xml", "cat", false });
  }
  std::vector<FaceDetection> faces;
  if (specs.empty() || image.empty())
  {
    return faces;
  }
  const std::string folder =
    p.CascadeDirectory.empty() ? DefaultCascadeDirectory() : p.CascadeDirectory;
  std::vector<std::shared_ptr<CachedCascade>> cascades(specs.size());
  for (size_t k = 0; k < specs.size(); ++k)
  {
    const std::string path = folder + "/" + specs[k].File;
    cascades[k] = LoadCascade(path);
    if (!cascades[k])
    {
      warnings.push_back("no " + std::string(specs[k].Kind) + " face detector: cannot read " +
        path + " (Debian package opencv-data); that cue is left out");
    }
  }

  // The detectors run on an 8-bit grey copy, reduced so the larger side is DetectionSize
  // (faces under the cascades' 24-pixel window, about a tenth of that side, are not
  // looked for), histogram-equalized as the cascades were trained.
  cv::Mat grey, bytes;
  if (image.channels() == 3)
  {
    cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  }
  else
  {
    grey = image;
  }
  const double scale =
    std::min(1.0, std::max(16, p.DetectionSize) / double(std::max(image.cols, image.rows)));
  cv::Mat small;
  if (scale < 1.0)
  {
    cv::resize(grey, small, cv::Size(), scale, scale, cv::INTER_AREA);
  }
  else
  {
    small = grey;
  }
  small.convertTo(bytes, CV_8U, 255.0);
  if (p.RowsFromBottom)
  {
    cv::flip(bytes, bytes, 0); // upright, as the cascades were trained
  }
  cv::equalizeHist(bytes, bytes);
  cv::Mat mirrored;
  cv::flip(bytes, mirrored, 1);
  const int minSide = 24; // the cascades' own window size
  if (std::min(bytes.cols, bytes.rows) < minSide)
  {
    return faces;
  }

  // One job per detector and direction, in parallel; each job's results in its own slot
  // so the order (and so the output) does not depend on the threads.
  struct Job
  {
    size_t Spec;
    bool Mirror;
  };
  std::vector<Job> jobs;
  for (size_t k = 0; k < specs.size(); ++k)
  {
    if (cascades[k])
    {
      jobs.push_back({ k, false });
      if (specs[k].Mirrored)
      {
        jobs.push_back({ k, true });
      }
    }
  }
  std::vector<std::vector<cv::Rect>> found(jobs.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(jobs.size())),
    [&](const cv::Range& range)
    {
      for (int j = range.start; j < range.end; ++j)
      {
        CachedCascade& cascade = *cascades[jobs[j].Spec];
        std::lock_guard<std::mutex> guard(cascade.Lock);
        cascade.Classifier.detectMultiScale(jobs[j].Mirror ? mirrored : bytes, found[j],
          p.ScaleFactor, 4, 0, cv::Size(minSide, minSide));
      }
    });
  for (size_t j = 0; j < jobs.size(); ++j)
  {
    for (cv::Rect r : found[j])
    {
      if (jobs[j].Mirror)
      {
        r.x = bytes.cols - r.x - r.width;
      }
      if (p.RowsFromBottom)
      {
        r.y = bytes.rows - r.y - r.height;
      }
      const cv::Rect box(static_cast<int>(std::lround(r.x / scale)),
        static_cast<int>(std::lround(r.y / scale)), static_cast<int>(std::lround(r.width / scale)),
        static_cast<int>(std::lround(r.height / scale)));
      faces.push_back({ box & cv::Rect(0, 0, image.cols, image.rows), specs[jobs[j].Spec].Kind });
    }
  }
  return faces;
}

cv::Mat FaceMap(const cv::Size& size, const std::vector<FaceDetection>& faces)
{
  cv::Mat map(size, CV_32F, cv::Scalar(0));
  for (const FaceDetection& face : faces)
  {
    const double cx = face.Box.x + 0.5 * face.Box.width, cy = face.Box.y + 0.5 * face.Box.height;
    const double sx = std::max(1.0, 0.5 * face.Box.width),
                 sy = std::max(1.0, 0.5 * face.Box.height);
    // The blob is below 1e-4 beyond 4.3 sigma: only that window is written.
    const int x0 = std::max(0, static_cast<int>(cx - 4.3 * sx));
    const int x1 = std::min(size.width, static_cast<int>(cx + 4.3 * sx) + 1);
    const int y0 = std::max(0, static_cast<int>(cy - 4.3 * sy));
    const int y1 = std::min(size.height, static_cast<int>(cy + 4.3 * sy) + 1);
    for (int j = y0; j < y1; ++j)
    {
      float* row = map.ptr<float>(j);
      const double dy = (j - cy) / sy;
      for (int i = x0; i < x1; ++i)
      {
        const double dx = (i - cx) / sx;
        row[i] = std::max(row[i], static_cast<float>(std::exp(-0.5 * (dx * dx + dy * dy))));
      }
    }
  }
  return map;
}

AttentionResult ComputeAttention(
  const cv::Mat& image, const AttentionParameters& p, bool conspicuity)
{
  AttentionResult result;
  const bool cues = p.Model == AttentionModel::IttiWithCues && !image.empty();
  // The face detectors run beside the Itti map, most of which is one thread's work.
  std::vector<std::string> faceWarnings;
  std::future<std::vector<FaceDetection>> faces;
  if (cues && p.FaceWeight > 0.0)
  {
    faces = std::async(std::launch::async,
      [&image, &p, &faceWarnings]() { return DetectFaces(image, p.Faces, faceWarnings); });
  }
  result.Itti = ComputeSaliency(image, p.Saliency, conspicuity);
  result.Warnings = result.Itti.Warnings;
  if (!cues)
  {
    result.Attention = result.Itti.Saliency;
    return result;
  }
  const cv::Size size = image.size();
  cv::Mat sum = p.SaliencyWeight * result.Itti.Saliency;
  if (faces.valid())
  {
    result.Detections = faces.get();
    result.Warnings.insert(result.Warnings.end(), faceWarnings.begin(), faceWarnings.end());
    result.Faces = FaceMap(size, result.Detections);
    sum += p.FaceWeight * result.Faces;
  }
  if (p.CenterWeight > 0.0)
  {
    result.CenterPrior = CenterPrior(size, p.CenterSigma);
    sum += p.CenterWeight * result.CenterPrior;
  }
  double hi = 0.0;
  cv::minMaxLoc(sum, nullptr, &hi);
  if (hi > 0.0)
  {
    // A true division, not a product with 1 / hi, so the maximum becomes exactly 1.
    const float h = static_cast<float>(hi);
    sum.forEach<float>([h](float& v, const int*) { v /= h; });
  }
  result.Attention = sum;
  return result;
}

} // namespace core
} // namespace accentpencil
