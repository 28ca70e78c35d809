// SPDX-License-Identifier: BSD-3-Clause
// accentpencil-attention: does the attention model find what people look at?
//
//   build/bin/accentpencil-attention [--no-drawing] [--fixations DIR] [--photos DIR]
//                                    [--normalization global|iterative] [--iterations N]
//                                    [--saliency-weight W] [--face-weight W]
//                                    [--center-weight W] [--center-sigma S]
//
// Two measures, each for every model in the same run, all through the same Draw Map
// (core::ComputeDrawMap: sqrt, Gaussian of 1/12 of the larger side, min-max):
//
// 1. Labelled subjects (Data/Photographs/subjects.json, boxes labelled by eye): per
//    photo the Draw Map's mean inside the box over its mean outside, and (unless
//    --no-drawing) the drawing's ink (1 - Pencil) inside over outside, the drawing made
//    by vtkAccentedPencilDrawing with that model (spectral residual and the centre
//    prior through its user-focus mask in REPLACE mode, so the same Draw Map and drawing).
// 2. Eye fixations (../shared/attention-train, 50 MIT1003 photographs with human fixation
//    maps; skipped with a message when absent): CC (Pearson correlation of the Draw Map
//    with the fixation map) and share (the fixation mass inside the Draw Map's top 25 %).
//
// The tuning options change the "cues" model only, for choosing its defaults.
#include "AttentionMeasures.h"
#include "Core/Attention.h"
#include "Core/DrawMap.h"

#include "vtkImageData.h"
#include "vtkSaliencyMap.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/saliency.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <dirent.h>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace core = accentpencil::core;
using namespace accentpencil::measures;

namespace
{

struct Model
{
  std::string Name;
  std::function<cv::Mat(const cv::Mat&)> Saliency;
  // How the drawing is made: with vtkSaliencyMap's model, or from the map as a mask.
  int VTKModel; // -1: through the focus mask
};

std::vector<std::string> ListJpegs(const std::string& folder)
{
  std::vector<std::string> names;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (dirent* e = readdir(dir))
    {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.substr(n.size() - 4) == ".jpg")
      {
        names.push_back(n);
      }
    }
    closedir(dir);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/**
 * --tune: the combination's weights by grid search, as Judd et al. learn theirs. The
 * Itti map and the faces are computed once per photograph; every (face weight, centre
 * weight, centre sigma) is then scored on the fixations (CC, the fit) and on the labelled
 * subjects (the check: the smallest and the mean Draw Map ratio).
 */
int Tune(const std::string& photos, const std::string& fixations, core::AttentionParameters p)
{
  struct Item
  {
    cv::Mat Itti, Faces, Target; // Target: the fixation map, or the box mask
    bool IsFixation;
    std::string Name;
  };
  std::vector<Item> items;
  p.CenterWeight = 0.0;
  for (const Subject& subject : ReadSubjects(photos + "/subjects.json"))
  {
    const cv::Mat photo = ReadPhoto(photos + "/" + subject.File);
    p.FaceWeight = 1.0;
    core::AttentionResult r = core::ComputeAttention(photo, p);
    items.push_back(
      { r.Itti.Saliency, r.Faces, BoxMask(photo.size(), subject.Box), false, subject.File });
  }
  for (const std::string& name : ListJpegs(fixations + "/stimuli"))
  {
    const cv::Mat photo = ReadPhoto(fixations + "/stimuli/" + name);
    cv::Mat fix = cv::imread(fixations + "/fixations/" + name, cv::IMREAD_GRAYSCALE);
    if (photo.empty() || fix.empty() || fix.size() != photo.size())
    {
      continue;
    }
    fix.convertTo(fix, CV_32F, 1.0 / 255.0);
    core::AttentionResult r = core::ComputeAttention(photo, p);
    items.push_back({ r.Itti.Saliency, r.Faces, fix, true, name });
  }
  std::printf("%6s %6s %6s | %7s %7s | %7s %7s %s\n", "face", "centre", "sigma", "CC", "share",
    "DM min", "DM mean", "subjects >= 1.2");
  const core::DrawMapParameters dmp;
  for (double fw : { 0.5, 1.0, 2.0 })
  {
    for (double cw : { 0.25, 0.5, 1.0, 2.0 })
    {
      for (double cs : { 0.2, 0.25, 0.3, 0.4 })
      {
        double cc = 0.0, share = 0.0, lo = INFINITY, mean = 0.0;
        std::string worst;
        int nf = 0, ns = 0, above = 0;
        for (const Item& item : items)
        {
          cv::Mat a = item.Itti + fw * item.Faces + cw * core::CenterPrior(item.Itti.size(), cs);
          double hi = 0.0;
          cv::minMaxLoc(a, nullptr, &hi);
          const cv::Mat dm = core::ComputeDrawMap(a / hi, dmp);
          if (item.IsFixation)
          {
            cc += Correlation(dm, item.Target);
            share += TopQuarterShare(dm, item.Target);
            ++nf;
          }
          else
          {
            const double r = InsideOverOutside(dm, item.Target);
            if (r < lo)
            {
              lo = r;
              worst = item.Name;
            }
            mean += r;
            above += r >= 1.2;
            ++ns;
          }
        }
        std::printf("%6.2f %6.2f %6.2f | %7.3f %7.3f | %7.2f %7.2f %d/%d (lowest: %s)\n", fw, cw,
          cs, nf ? cc / nf : 0.0, nf ? share / nf : 0.0, lo, ns ? mean / ns : 0.0, above, ns,
          worst.c_str());
      }
    }
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  std::string photos = std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs";
  std::string fixations = std::string(ACCENTPENCIL_SOURCE_DIR) + "/../shared/attention-train";
  bool drawing = true, tune = false, accentuationOnly = false;
  DrawOptions options;
  core::AttentionParameters cues; // the defaults, as the filters use them
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    auto next = [&]() -> std::string
    {
      if (a + 1 >= argc)
      {
        std::fprintf(stderr, "%s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--no-drawing")
      drawing = false;
    else if (arg == "--tune")
      tune = true;
    else if (arg == "--accentuation")
      accentuationOnly = true;
    else if (arg == "--detail-mapping")
      options.DetailMapping = next() == "linear" ? 0 : 1;
    else if (arg == "--full-detail-share")
      options.FullDetailShare = std::stod(next());
    else if (arg == "--omitted-share")
      options.OmittedShare = std::stod(next());
    else if (arg == "--contrast-top")
      options.ContrastTop = std::stod(next());
    else if (arg == "--contrast-bottom")
      options.ContrastBottom = std::stod(next());
    else if (arg == "--photos")
      photos = next();
    else if (arg == "--fixations")
      fixations = next();
    else if (arg == "--normalization")
      cues.Saliency.Normalization = next() == "global" ? core::SaliencyNormalization::Global1998
                                                       : core::SaliencyNormalization::Iterative2001;
    else if (arg == "--iterations")
      cues.Saliency.NormalizationIterations = std::stoi(next());
    else if (arg == "--saliency-weight")
      cues.SaliencyWeight = std::stod(next());
    else if (arg == "--face-weight")
      cues.FaceWeight = std::stod(next());
    else if (arg == "--center-weight")
      cues.CenterWeight = std::stod(next());
    else if (arg == "--center-sigma")
      cues.CenterSigma = std::stod(next());
    else
    {
      std::fprintf(stderr, "usage: see the comment at the top of BenchmarkAttention.cxx\n");
      return 2;
    }
  }

  if (tune)
  {
    return Tune(photos, fixations, cues);
  }
  core::AttentionParameters itti;
  itti.Model = core::AttentionModel::Itti1998;
  itti.Saliency.Normalization = core::SaliencyNormalization::Global1998;
  core::AttentionParameters itti2001 = itti;
  itti2001.Saliency.Normalization = core::SaliencyNormalization::Iterative2001;
  itti2001.Saliency.NormalizationIterations = cues.Saliency.NormalizationIterations;
  const double centerSigma = cues.CenterSigma;
  const std::vector<Model> models = {
    { "itti1998", [&](const cv::Mat& m) { return core::ComputeAttention(m, itti).Attention; },
      vtkSaliencyMap::ITTI_1998 },
    { "itti-iterative",
      [&](const cv::Mat& m) { return core::ComputeAttention(m, itti2001).Attention; }, -2 },
    { "cues", [&](const cv::Mat& m) { return core::ComputeAttention(m, cues).Attention; },
      vtkSaliencyMap::ITTI_WITH_CUES },
    { "spectral-residual", SpectralResidual, -1 },
    { "center-only", [&](const cv::Mat& m) { return core::CenterPrior(m.size(), centerSigma); },
      -1 },
  };
  const core::DrawMapParameters dmp;

  // 1. Labelled subjects. The default model's and the uniform drawings are kept for 2.
  std::map<std::string, cv::Mat> accentuated, uniform;
  const std::vector<Subject> subjects = ReadSubjects(photos + "/subjects.json");
  if (!accentuationOnly)
  {
    std::printf("Labelled subjects (%zu photos, %s/subjects.json): Draw Map mean inside the box / "
                "outside%s\n",
      subjects.size(), photos.c_str(),
      drawing ? "; ink inside / outside (uniform drawing: ink)" : "");
    std::printf("%-20s", "photo");
    for (const Model& m : models)
    {
      std::printf(" %18s", m.Name.c_str());
    }
    std::printf("%s\n", drawing ? "  | ink: uniform" : "");
    std::vector<std::vector<double>> dmRatios(models.size()), inkRatios(models.size());
    std::vector<double> uniformInk;
    std::vector<double> times(models.size(), 0.0), medians(models.size(), 0.0);
    for (const Subject& subject : subjects)
    {
      const cv::Mat photo = ReadPhoto(photos + "/" + subject.File);
      if (photo.empty())
      {
        std::fprintf(stderr, "cannot read %s\n", subject.File.c_str());
        return 1;
      }
      const cv::Mat mask = BoxMask(photo.size(), subject.Box);
      std::printf("%-20s", subject.File.c_str());
      for (size_t k = 0; k < models.size(); ++k)
      {
        const auto t0 = std::chrono::steady_clock::now();
        const cv::Mat s = models[k].Saliency(photo);
        times[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        {
          // How peaked the raw map is: its median as a share of its maximum.
          std::vector<float> v(s.begin<float>(), s.end<float>());
          std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
          double hi = 0.0;
          cv::minMaxLoc(s, nullptr, &hi);
          medians[k] += hi > 0.0 ? v[v.size() / 2] / hi / subjects.size() : 0.0;
        }
        const double dm = InsideOverOutside(core::ComputeDrawMap(s, dmp), mask);
        dmRatios[k].push_back(dm);
        if (drawing)
        {
          const cv::Mat pencil =
            MapOf(Draw(photo, models[k].VTKModel, s, false, options), "Pencil");
          if (models[k].VTKModel == vtkSaliencyMap::ITTI_WITH_CUES)
          {
            accentuated[subject.File] = pencil; // reused by the accentuation table
          }
          const double ink = InsideOverOutside(1.0 - pencil, mask);
          inkRatios[k].push_back(ink);
          std::printf("   %6.2f ink %6.2f", dm, ink);
        }
        else
        {
          std::printf(" %18.2f", dm);
        }
      }
      if (drawing)
      {
        uniform[subject.File] = MapOf(Draw(photo, 0, cv::Mat(), true, options), "Pencil");
        uniformInk.push_back(InsideOverOutside(1.0 - uniform[subject.File], mask));
        std::printf("  | %6.2f", uniformInk.back());
      }
      std::printf("\n");
      std::fflush(stdout);
    }
    auto summary = [](const std::vector<double>& v, double floor)
    {
      double sum = 0.0, lo = INFINITY;
      int above = 0;
      for (double x : v)
      {
        sum += x;
        lo = std::min(lo, x);
        above += x >= floor;
      }
      char text[96];
      std::snprintf(text, sizeof text, "mean %.2f, min %.2f, %d/%zu >= %.1f",
        v.empty() ? 0.0 : sum / v.size(), lo, above, v.size(), floor);
      return std::string(text);
    };
    for (size_t k = 0; k < models.size(); ++k)
    {
      std::printf(
        "  %-18s Draw Map: %s", models[k].Name.c_str(), summary(dmRatios[k], 1.2).c_str());
      if (drawing)
      {
        std::printf("; ink: %s", summary(inkRatios[k], 1.2).c_str());
      }
      std::printf("; map %.0f ms per photo, median %.2f of its maximum\n",
        1000.0 * times[k] / std::max<size_t>(1, subjects.size()), medians[k]);
    }
    if (drawing)
    {
      std::printf("  %-18s ink: %s\n", "uniform drawing", summary(uniformInk, 1.2).c_str());
    }
  }

  // 2. The accentuation with the default model, against the uniform drawing.
  if (drawing)
  {
    std::printf("\nAccentuation (default model) against the uniform drawing (Mao 2001): tone "
                "correlation with the photo in the core of the box, blank paper (Pencil >= 0.8) "
                "outside the box, ink inside / outside\n");
    std::printf("%-20s %10s %10s | %10s %10s | %10s %10s\n", "photo", "tone acc.", "uniform",
      "blank acc.", "uniform", "ink acc.", "uniform");
    double toneGap = INFINITY, sums[6] = { 0, 0, 0, 0, 0, 0 };
    int blankWins = 0;
    for (const Subject& subject : subjects)
    {
      const cv::Mat photo = ReadPhoto(photos + "/" + subject.File);
      const cv::Mat box = BoxMask(photo.size(), subject.Box);
      const cv::Mat core = BoxMask(photo.size(), CoreOfBox(subject.Box));
      // The drawings of section 1 when it ran, else drawn here.
      const auto drawn = [&](std::map<std::string, cv::Mat>& cache, bool isUniform)
      {
        cv::Mat& pencil = cache[subject.File];
        if (pencil.empty())
        {
          pencil = MapOf(
            Draw(photo, vtkSaliencyMap::ITTI_WITH_CUES, cv::Mat(), isUniform, options), "Pencil");
        }
        return pencil;
      };
      const cv::Mat a = drawn(accentuated, false), u = drawn(uniform, true);
      const double f[6] = { ToneCorrelation(a, photo, core), ToneCorrelation(u, photo, core),
        BlankShare(a, ~box), BlankShare(u, ~box), InsideOverOutside(1.0 - a, box),
        InsideOverOutside(1.0 - u, box) };
      std::printf("%-20s %10.2f %10.2f | %10.2f %10.2f | %10.2f %10.2f\n", subject.File.c_str(),
        f[0], f[1], f[2], f[3], f[4], f[5]);
      for (int k = 0; k < 6; ++k)
      {
        sums[k] += f[k] / subjects.size();
      }
      toneGap = std::min(toneGap, f[0] - f[1]);
      blankWins += f[2] >= f[3] + 0.2;
    }
    std::printf("%-20s %10.2f %10.2f | %10.2f %10.2f | %10.2f %10.2f\n", "mean", sums[0], sums[1],
      sums[2], sums[3], sums[4], sums[5]);
    std::printf("  tone: accentuated minus uniform at least %.2f; blank outside at least uniform "
                "+ 0.2 on %d of %zu photos\n",
      toneGap, blankWins, subjects.size());
  }

  // 3. Eye fixations.
  if (accentuationOnly)
  {
    return 0;
  }
  const std::vector<std::string> stimuli = ListJpegs(fixations + "/stimuli");
  if (stimuli.empty())
  {
    std::printf(
      "\nEye fixations: %s/stimuli not found; skipped (see ../shared/attention-train/README.md)\n",
      fixations.c_str());
    return 0;
  }
  std::printf("\nEye fixations (%zu photographs, %s): Draw Map against the fixation map\n",
    stimuli.size(), fixations.c_str());
  std::vector<double> cc(models.size(), 0.0), share(models.size(), 0.0);
  for (const std::string& name : stimuli)
  {
    const cv::Mat photo = ReadPhoto(fixations + "/stimuli/" + name);
    cv::Mat fix = cv::imread(fixations + "/fixations/" + name, cv::IMREAD_GRAYSCALE);
    if (photo.empty() || fix.empty())
    {
      continue;
    }
    fix.convertTo(fix, CV_32F, 1.0 / 255.0);
    for (size_t k = 0; k < models.size(); ++k)
    {
      cv::Mat dm = core::ComputeDrawMap(models[k].Saliency(photo), dmp);
      if (dm.size() != fix.size())
      {
        cv::resize(dm, dm, fix.size(), 0, 0, cv::INTER_LINEAR);
      }
      cc[k] += Correlation(dm, fix) / stimuli.size();
      share[k] += TopQuarterShare(dm, fix) / stimuli.size();
    }
  }
  std::printf("%-20s %8s %8s\n", "model", "CC", "share");
  for (size_t k = 0; k < models.size(); ++k)
  {
    std::printf("%-20s %8.3f %8.3f\n", models[k].Name.c_str(), cc[k], share[k]);
  }
  return 0;
}
