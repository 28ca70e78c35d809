// SPDX-License-Identifier: BSD-3-Clause
// accentpencil-benchmark: per-stage times and throughput, printed as a table.
//
//   build/bin/accentpencil-benchmark [--repeat N] [--quick]
//
// Every figure is the median (and the best) of N runs (default 5) of the VTK filter as a user runs
// it (array conversion, noise, LIC, output array), on a vortex field.
#include "vtkAccentedPencilDrawing.h"
#include "vtkDrawMap.h"
#include "vtkGaborOrientationField.h"
#include "vtkLineIntegralConvolution.h"

#include "LineIntegralConvolution.h" // the core: its tracers
#include "vtkMultiResolutionImage.h"
#include "vtkPencilComposite.h"
#include "vtkPencilEdges.h"
#include "vtkPencilStrokes.h"
#include "vtkSaliencyMap.h"
#include "vtkUnsignedCharArray.h"

#include <opencv2/core.hpp>
#include <opencv2/photo.hpp>

#include <sys/resource.h>

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageResize.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace
{

vtkSmartPointer<vtkImageData> MakeVortex(int width, int height)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  const double cx = 0.5 * width, cy = 0.5 * height;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      // A vortex with a sink: spirals, so streamlines are curved everywhere.
      const double x = i - cx, y = j - cy;
      v->SetTuple3(static_cast<vtkIdType>(j) * width + i, -y - 0.2 * x, x - 0.2 * y, 0.0);
    }
  }
  image->GetPointData()->SetVectors(v);
  return image;
}

/// Milliseconds of N runs: the median, and the best (this shared host's timings jitter
/// by tens of percent from run to run, so both are printed).
struct Timing
{
  double Median = 0;
  double Best = 0;
  Timing& operator+=(const Timing& t)
  {
    this->Median += t.Median;
    this->Best += t.Best;
    return *this;
  }
};

template <typename F>
Timing MedianMilliseconds(int repeat, const F& run)
{
  std::vector<double> times;
  for (int r = 0; r < repeat; ++r)
  {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    const auto t1 = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(times.begin(), times.end());
  return Timing{ times[times.size() / 2], times.front() };
}

/// Milliseconds of `a` and of `b` run in turn, `pairs` times, and per pair the ratio
/// a / b: the median and range of those ratios. The host's speed drifts by tens of percent
/// within minutes, so runs a fraction of a second apart compare better than medians of
/// runs taken minutes apart.
template <typename A, typename B>
void PairedRatio(int pairs, const A& a, const B& b, double& median, double& low, double& high)
{
  auto milliseconds = [](const auto& run)
  {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  std::vector<double> ratios;
  for (int r = 0; r < pairs; ++r)
  {
    const double ta = milliseconds(a);
    ratios.push_back(ta / milliseconds(b));
  }
  std::sort(ratios.begin(), ratios.end());
  median = ratios[ratios.size() / 2];
  low = ratios.front();
  high = ratios.back();
}

void Row(const char* stage, int w, int h, const std::string& setting, int threads, const Timing& t)
{
  std::printf("%-34s %5dx%-5d %-34s %2d  %9.1f ms  %8.2f Mpixel/s  (best %.1f ms)\n", stage, w, h,
    setting.c_str(), threads, t.Median, w * static_cast<double>(h) / (t.Median * 1e3), t.Best);
}

Timing TimeLIC(vtkImageData* image, int threads, int halfLength, int algorithm, int repeat,
  int boundary = vtkLineIntegralConvolution::STOP)
{
  vtkNew<vtkLineIntegralConvolution> lic;
  lic->SetInputData(image);
  lic->SetKernelHalfLength(halfLength);
  lic->SetAlgorithm(algorithm);
  lic->SetBoundary(boundary);
  lic->SetNumberOfThreads(threads);
  lic->Update(); // warm-up (allocations, thread pool)
  return MedianMilliseconds(repeat,
    [&]
    {
      lic->Modified();
      lic->Update();
    });
}

/// A bundled photograph resized to width x height (bicubic), as unsigned char RGB.
vtkSmartPointer<vtkImageData> MakePhotograph(int width, int height)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(ACCENTPENCIL_SOURCE_DIR "/Data/Photographs/chelsea.png");
  vtkNew<vtkImageResize> resize;
  resize->SetInputConnection(reader->GetOutputPort());
  resize->SetOutputDimensions(width, height, 1);
  resize->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(resize->GetOutput());
  return image;
}

void BenchmarkSaliency(int width, int height, int repeat, int threads)
{
  auto photo = MakePhotograph(width, height);
  // The paper's model (Itti 1998, global N(.)), then the default (with faces and the
  // centre prior, iterative N(.)), timed alike.
  vtkNew<vtkSaliencyMap> paper;
  paper->SetInputData(photo);
  paper->SetModelToItti1998();
  paper->SetNormalizationToGlobal1998();
  paper->Update();
  const Timing paperMs = MedianMilliseconds(repeat,
    [&]
    {
      paper->Modified();
      paper->Update();
    });
  Row(
    "Saliency (vtkSaliencyMap)", width, height, "Itti 1998 (the paper's model)", threads, paperMs);
  vtkNew<vtkSaliencyMap> saliency;
  saliency->SetInputData(photo);
  saliency->Update();
  const Timing ms = MedianMilliseconds(repeat,
    [&]
    {
      saliency->Modified();
      saliency->Update();
    });
  Row("Saliency (vtkSaliencyMap)", width, height, "default: + faces + centre, iterative", threads,
    ms);
  vtkNew<vtkImageData> withSaliency;
  withSaliency->ShallowCopy(saliency->GetOutput());
  vtkNew<vtkDrawMap> drawMap;
  drawMap->SetInputData(withSaliency);
  drawMap->Update();
  const Timing dm = MedianMilliseconds(repeat,
    [&]
    {
      drawMap->Modified();
      drawMap->Update();
    });
  Row("Draw Map (vtkDrawMap)", width, height, "sigma = 1/12 of the larger side", threads, dm);
}

double PeakMegabytes()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // kilobytes on Linux
}

/// The whole drawing, stage by stage, then as the one filter, then cv::pencilSketch.
void BenchmarkDrawing(int width, int height, int repeat, int threads, int licAlgorithm)
{
  auto photo = MakePhotograph(width, height);
  vtkNew<vtkSaliencyMap> saliency;
  vtkNew<vtkDrawMap> drawMap;
  vtkNew<vtkGaborOrientationField> field;
  vtkNew<vtkMultiResolutionImage> multiResolution;
  vtkNew<vtkPencilEdges> edges;
  vtkNew<vtkPencilStrokes> strokes;
  vtkNew<vtkPencilComposite> composite;
  saliency->SetInputData(photo);
  const char* pixels = photo->GetPointData()->GetScalars()->GetName();
  vtkAlgorithm* chain[] = { saliency, drawMap, field, multiResolution, edges, strokes, composite };
  const char* names[] = { "  saliency", "  draw map", "  orientation field", "  multi-resolution",
    "  edges", "  strokes", "  composite" };
  for (int k = 1; k < 7; ++k)
  {
    chain[k]->SetInputConnection(chain[k - 1]->GetOutputPort());
  }
  for (vtkAlgorithm* stage : { static_cast<vtkAlgorithm*>(field),
         static_cast<vtkAlgorithm*>(multiResolution), static_cast<vtkAlgorithm*>(strokes) })
  {
    stage->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, pixels);
  }
  edges->SetAlgorithm(licAlgorithm);
  strokes->SetAlgorithm(licAlgorithm);
  const std::string lic = licAlgorithm ? "LIC streamline-reuse" : "LIC per-pixel";
  Timing total;
  for (int k = 0; k < 7; ++k)
  {
    for (int u = 0; u <= k; ++u)
    {
      chain[u]->Update(); // upstream cached
    }
    const Timing ms = MedianMilliseconds(repeat,
      [&]
      {
        chain[k]->Modified();
        chain[k]->Update();
      });
    total += ms;
    Row(names[k], width, height, lic, threads, ms);
  }
  Row("  sum of the stages", width, height, lic, threads, total);
  vtkNew<vtkAccentedPencilDrawing> drawing;
  drawing->SetInputData(photo);
  drawing->SetLICAlgorithm(licAlgorithm);
  const Timing whole = MedianMilliseconds(repeat,
    [&]
    {
      drawing->Modified();
      drawing->Update();
    });
  Row("Accentuated drawing (one filter)", width, height, lic, threads, whole);
  // As accent-pencil runs it: the drawing alone, no intermediate arrays.
  drawing->KeepIntermediatesOff();
  const Timing alone = MedianMilliseconds(repeat,
    [&]
    {
      drawing->Modified();
      drawing->Update();
    });
  Row("  the drawing alone (no stages kept)", width, height, lic, threads, alone);
  // In colour pencils (the 24-pencil box, two pencils a pixel), the same way.
  drawing->SetColorModeToColorPencils();
  const Timing colored = MedianMilliseconds(repeat,
    [&]
    {
      drawing->Modified();
      drawing->Update();
    });
  Row("  in colour pencils, alone", width, height, lic, threads, colored);
  drawing->SetColorModeToGrey();

  // OpenCV's pencilSketch on the same pixels (BGR, top row first does not matter here).
  vtkDataArray* rgb = photo->GetPointData()->GetScalars();
  cv::Mat bgr(height, width, CV_8UC3);
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      bgr.ptr<unsigned char>()[3 * i + 2 - c] = static_cast<unsigned char>(rgb->GetComponent(i, c));
    }
  }
  cv::Mat grey, colour;
  const Timing sketch = MedianMilliseconds(repeat, [&] { cv::pencilSketch(bgr, grey, colour); });
  Row("cv::pencilSketch (grey and colour)", width, height, "defaults", threads, sketch);
  std::printf("%-34s %5dx%-5d ratios (medians, this run): drawing alone / pencilSketch %.2f, "
              "one filter / pencilSketch %.2f, one filter / sum of the stages %.2f, colour / "
              "grey drawing %.2f\n",
    "", width, height, alone.Median / sketch.Median, whole.Median / sketch.Median,
    whole.Median / total.Median, colored.Median / alone.Median);
  double median = 0, low = 0, high = 0;
  PairedRatio(
    repeat,
    [&]
    {
      drawing->Modified();
      drawing->Update();
    },
    [&] { cv::pencilSketch(bgr, grey, colour); }, median, low, high);
  std::printf("%-34s %5dx%-5d paired (the two in turn, %d pairs): drawing alone / pencilSketch "
              "median %.2f (%.2f-%.2f)\n",
    "", width, height, repeat, median, low, high);
  // The one filter against the seven stages, the same way: each pair runs the whole chain
  // (its first stage modified, so every stage runs again) and the one filter with every
  // intermediate kept, as the stages keep theirs.
  drawing->KeepIntermediatesOn();
  PairedRatio(
    repeat,
    [&]
    {
      drawing->Modified();
      drawing->Update();
    },
    [&]
    {
      saliency->Modified();
      composite->Update();
    },
    median, low, high);
  std::printf("%-34s %5dx%-5d paired (the two in turn, %d pairs): one filter / the seven stages "
              "median %.2f (%.2f-%.2f)\n",
    "", width, height, repeat, median, low, high);
  std::printf(
    "%-34s %5dx%-5d peak resident memory so far: %.0f MB\n", "", width, height, PeakMegabytes());
}

} // namespace

int main(int argc, char* argv[])
{
  int repeat = 5;
  bool quick = false;
  for (int a = 1; a < argc; ++a)
  {
    if (!std::strcmp(argv[a], "--repeat") && a + 1 < argc)
    {
      repeat = std::max(1, std::atoi(argv[++a]));
    }
    else if (!std::strcmp(argv[a], "--quick"))
    {
      quick = true;
      repeat = 1;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--repeat N] [--quick]\n", argv[0]);
      return 2;
    }
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("accentpencil-benchmark: median of %d run(s), %d core(s), LIC tracer %s: %s\n",
    repeat, cores, vtkLineIntegralConvolution::GetTracerName(),
    accentpencil::core::LICTracerChoice());
  // Every tracer this CPU has, on the same per-pixel LIC (962 x 642, box 21, RK2): which
  // wins where (the calibration above runs the same LIC at 96 x 72).
  using accentpencil::core::LICTracer;
  const std::pair<LICTracer, const char*> tracers[] = { { LICTracer::Portable, "portable" },
    { LICTracer::SSE41, "SSE4.1" }, { LICTracer::AVX2, "AVX2" }, { LICTracer::AVX512, "AVX-512" } };
  for (const auto& tracer : tracers)
  {
    const double ms = accentpencil::core::LICTracerTime(tracer.first, 962, 642, repeat);
    if (ms >= 0.0)
    {
      std::printf(
        "  LIC tracer %-8s 962x642, box 21, per pixel, all threads: %.1f ms (best of %d)\n",
        tracer.second, ms, repeat);
    }
  }
  std::printf("\n");
  std::printf(
    "%-34s %-11s %-34s %2s  %12s  %17s\n", "stage", "size", "setting", "th", "time", "throughput");

  struct Size
  {
    int W, H;
  };
  const std::vector<Size> sizes =
    quick ? std::vector<Size>{ { 962, 642 } } : std::vector<Size>{ { 962, 642 }, { 1024, 1024 } };
  const char* algorithmName[2] = { "per-pixel", "streamline-reuse" };
  for (const Size& s : sizes)
  {
    auto image = MakeVortex(s.W, s.H);
    for (int algorithm : { 0, 1 })
    {
      for (int threads : { 1, cores })
      {
        const Timing ms = TimeLIC(image, threads, 10, algorithm, repeat);
        Row("LIC (vtkLineIntegralConvolution)", s.W, s.H,
          std::string("box 21, RK2 bilinear, ") + algorithmName[algorithm], threads, ms);
      }
    }
  }
  BenchmarkSaliency(962, 642, repeat, cores);
  BenchmarkDrawing(962, 642, repeat, cores, 0);
  BenchmarkDrawing(962, 642, repeat, cores, 1);
  if (!quick)
  {
    BenchmarkSaliency(4096, 4096, std::min(repeat, 3), cores);
    BenchmarkDrawing(4896, 3264, 1, cores, 1); // 16 megapixels
    BenchmarkDrawing(4896, 3264, 1, cores, 0);
  }
  // Cost against kernel length (full 21..161-sample kernels).
  auto image = MakeVortex(962, 642);
  for (int algorithm : { 0, 1 })
  {
    for (int length : { 11, 21, 41, 81 })
    {
      if (quick && length > 21)
      {
        continue;
      }
      const int half = (length - 1) / 2;
      const Timing ms = TimeLIC(image, cores, half, algorithm, repeat);
      Row("LIC kernel length", 962, 642,
        "box " + std::to_string(length) + ", " + algorithmName[algorithm], cores, ms);
    }
  }
  for (int algorithm : { 0, 1 })
  {
    const Timing ms =
      TimeLIC(image, cores, 10, algorithm, repeat, vtkLineIntegralConvolution::PERIODIC);
    Row("LIC periodic boundary", 962, 642, std::string("box 21, ") + algorithmName[algorithm],
      cores, ms);
  }
  if (!quick)
  {
    auto large = MakeVortex(4096, 4096);
    for (int algorithm : { 0, 1 })
    {
      const Timing ms = TimeLIC(large, cores, 10, algorithm, std::min(repeat, 3));
      Row("LIC large", 4096, 4096, std::string("box 21, ") + algorithmName[algorithm], cores, ms);
    }
  }
  return 0;
}
