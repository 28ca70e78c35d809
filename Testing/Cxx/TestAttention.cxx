// SPDX-License-Identifier: BSD-3-Clause
// The attention model against what it must find: subject boxes labelled by eye on the
// shipped photographs (Data/Photographs/subjects.json), faces where there are faces and
// none where there are none. The measures are those of accentpencil-attention.
#include "AccentPencilTestHelpers.h"
#include "AttentionMeasures.h"

#include "vtkAccentedPencilDrawing.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSaliencyMap.h"

#include "Core/DrawMap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

namespace measures = accentpencil::measures;
namespace core = accentpencil::core;

namespace
{

const std::string Photos = std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/";

struct Drawn
{
  double DrawMap, Ink, UniformInk, SpectralResidualDrawMap;
  double Edges, UniformEdges; ///< edge pixels (Edges < 0.5) inside / outside the box
  double Tone, UniformTone;   ///< tone correlation with the photo in the box's core
  double Blank, UniformBlank; ///< share of blank paper outside the box
  int Faces;
};

/// Every shipped photo drawn with the defaults and uniform, measured in its box.
std::map<std::string, Drawn> DrawnSubjects()
{
  std::map<std::string, Drawn> drawn;
  for (const measures::Subject& subject : measures::ReadSubjects(Photos + "subjects.json"))
  {
    const cv::Mat photo = measures::ReadPhoto(Photos + subject.File);
    EXPECT_FALSE(photo.empty()) << subject.File;
    if (photo.empty())
    {
      continue;
    }
    const cv::Mat box = measures::BoxMask(photo.size(), subject.Box);
    vtkSmartPointer<vtkImageData> drawing =
      measures::Draw(photo, vtkSaliencyMap::ITTI_WITH_CUES, cv::Mat(), false);
    vtkSmartPointer<vtkImageData> uniform =
      measures::Draw(photo, vtkSaliencyMap::ITTI_WITH_CUES, cv::Mat(), true);
    Drawn d;
    // The paper's Draw Map of the model's saliency (before the detail mapping), as
    // spectral residual's below: the same yardstick for both models.
    d.DrawMap = measures::InsideOverOutside(
      core::ComputeDrawMap(measures::MapOf(drawing, "Saliency"), core::DrawMapParameters()), box);
    const cv::Mat pencil = measures::MapOf(drawing, "Pencil");
    const cv::Mat uniformPencil = measures::MapOf(uniform, "Pencil");
    d.Ink = measures::InsideOverOutside(1.0 - pencil, box);
    d.UniformInk = measures::InsideOverOutside(1.0 - uniformPencil, box);
    const auto edgeRatio = [&box](vtkImageData* image)
    {
      cv::Mat edgePixels;
      cv::Mat(measures::MapOf(image, "Edges") < 0.5).convertTo(edgePixels, CV_32F, 1.0 / 255.0);
      return measures::InsideOverOutside(edgePixels, box);
    };
    d.Edges = edgeRatio(drawing);
    d.UniformEdges = edgeRatio(uniform);
    const cv::Mat core = measures::BoxMask(photo.size(), measures::CoreOfBox(subject.Box));
    d.Tone = measures::ToneCorrelation(pencil, photo, core);
    d.UniformTone = measures::ToneCorrelation(uniformPencil, photo, core);
    d.Blank = measures::BlankShare(pencil, ~box);
    d.UniformBlank = measures::BlankShare(uniformPencil, ~box);
    d.SpectralResidualDrawMap = measures::InsideOverOutside(
      core::ComputeDrawMap(measures::SpectralResidual(photo), core::DrawMapParameters()), box);
    auto* faces = vtkIntArray::SafeDownCast(drawing->GetFieldData()->GetArray("FaceCount"));
    d.Faces = faces ? faces->GetValue(0) : -1;
    std::printf("%-20s Draw Map in/out %.2f (spectral residual %.2f), ink in/out %.2f "
                "(uniform %.2f), edges in/out %.2f (uniform %.2f), tone in the core %.2f (uniform "
                "%.2f), blank outside %.2f (uniform %.2f), faces %d\n",
      subject.File.c_str(), d.DrawMap, d.SpectralResidualDrawMap, d.Ink, d.UniformInk, d.Edges,
      d.UniformEdges, d.Tone, d.UniformTone, d.Blank, d.UniformBlank, d.Faces);
    drawn[subject.File] = d;
  }
  return drawn;
}

} // namespace

// One test, since drawing the 16 photographs twice is the cost: each part says what failed.
TEST(Attention, LabelledSubjectsGetTheFocusTheInkAndTheEdges)
{
  const std::map<std::string, Drawn> drawn = DrawnSubjects();
  ASSERT_GE(drawn.size(), 15u) << "the subject benchmark needs at least 15 photographs";

  // 1. The Draw Map: every subject at least 1.2x its surroundings, and better on average
  //    than an independent, well-known model through the very same Draw Map.
  double sum = 0.0, sumSR = 0.0;
  for (const auto& entry : drawn)
  {
    EXPECT_GE(entry.second.DrawMap, 1.2) << entry.first << ": Draw Map inside / outside";
    sum += entry.second.DrawMap;
    sumSR += entry.second.SpectralResidualDrawMap;
  }
  EXPECT_GT(sum / drawn.size(), sumSR / drawn.size()) << "mean against spectral residual";

  // 2. The drawing itself, not its Draw Map: more ink inside the box than outside, and a
  //    larger ratio than the unaccentuated drawing of the same photo has; over the set,
  //    clearly larger. Edges likewise.
  double ink = 0.0, edges = 0.0;
  for (const auto& entry : drawn)
  {
    EXPECT_GT(entry.second.Ink, 1.0) << entry.first << ": ink inside / outside";
    EXPECT_GT(entry.second.Ink, entry.second.UniformInk) << entry.first << ": against uniform";
    // (>=: a low-key photo may have no edge outside its box in either drawing, inf = inf.)
    EXPECT_GE(entry.second.Edges, entry.second.UniformEdges) << entry.first << ": edges";
    ink += entry.second.Ink / entry.second.UniformInk / drawn.size();
    edges += std::min(10.0, entry.second.Edges / entry.second.UniformEdges) / drawn.size();
  }
  EXPECT_GT(ink, 1.4) << "mean of accentuated / uniform ink ratios";
  EXPECT_GT(edges, 1.4) << "mean of accentuated / uniform edge ratios (each capped at 10)";

  // 3. Like an artist's drawing: the subject's core drawn as faithfully as the uniform
  //    drawing draws it, and the surround left as paper on most photographs.
  int moreBlank = 0;
  for (const auto& entry : drawn)
  {
    EXPECT_GE(entry.second.Tone, entry.second.UniformTone - 0.05)
      << entry.first << ": tone in the core of the subject";
    moreBlank += entry.second.Blank >= entry.second.UniformBlank + 0.2;
  }
  EXPECT_GE(moreBlank, static_cast<int>(drawn.size()) * 3 / 4)
    << "photos whose surround is at least 0.2 more blank paper than the uniform drawing's";

  // 4. Faces in the portraits, and no spurious face in the photographs without one.
  for (const char* portrait : { "astronaut.png", "grace_hopper.jpg" })
  {
    ASSERT_TRUE(drawn.count(portrait));
    EXPECT_GE(drawn.at(portrait).Faces, 1) << portrait;
  }
  for (const char* faceless : { "chelsea.png", "coffee.png", "rocket.jpg", "flower.jpg", "kite.jpg",
         "one_stands_out.jpg", "leaf.jpg", "pier.jpg", "darkest_hour.jpg" })
  {
    ASSERT_TRUE(drawn.count(faceless));
    EXPECT_EQ(drawn.at(faceless).Faces, 0) << faceless << ": a face where there is none";
  }
}

TEST(Attention, TheFaceCueSitsOnTheFaceInsideTheBox)
{
  const cv::Mat photo = measures::ReadPhoto(Photos + "astronaut.png");
  vtkSmartPointer<vtkImageData> image = measures::ToVTK(photo);
  vtkNew<vtkSaliencyMap> saliency;
  saliency->SetInputData(image);
  saliency->Update();
  const cv::Mat faces = measures::MapOf(saliency->GetOutput(), "FaceAttention");
  ASSERT_FALSE(faces.empty());
  ASSERT_FALSE(measures::MapOf(saliency->GetOutput(), "CenterPrior").empty());
  ASSERT_FALSE(measures::MapOf(saliency->GetOutput(), "IttiSaliency").empty());
  cv::Point peak;
  double hi = 0.0;
  cv::minMaxLoc(faces, nullptr, &hi, nullptr, &peak);
  EXPECT_NEAR(hi, 1.0, 1e-3);
  for (const measures::Subject& s : measures::ReadSubjects(Photos + "subjects.json"))
  {
    if (s.File == "astronaut.png")
    {
      EXPECT_TRUE(measures::BoxMask(photo.size(), s.Box).at<unsigned char>(peak) > 0)
        << "the face blob's peak " << peak << " is outside the labelled face";
    }
  }
}

TEST(Attention, MissingFaceDetectorsWarnAndLeaveTheCueOut)
{
  const cv::Mat photo = measures::ReadPhoto(Photos + "astronaut.png");
  vtkSmartPointer<vtkImageData> image = measures::ToVTK(photo);
  vtkNew<vtkSaliencyMap> saliency;
  saliency->SetInputData(image);
  saliency->SetFaceCascadeDirectory("/nonexistent/opencv4");
  auto recorder = accentpencil::testing::RecordErrors(saliency);
  saliency->Update();
  EXPECT_NE(recorder->Warnings.find("opencv-data"), std::string::npos) << recorder->Warnings;
  EXPECT_TRUE(recorder->Errors.empty()) << recorder->Errors;
  const cv::Mat faces = measures::MapOf(saliency->GetOutput(), "FaceAttention");
  ASSERT_FALSE(faces.empty());
  EXPECT_EQ(cv::countNonZero(faces), 0);
  ASSERT_FALSE(measures::MapOf(saliency->GetOutput(), "Saliency").empty());
}

TEST(Attention, ThePapersModelIsTheIttiMapAlone)
{
  const cv::Mat photo = measures::ReadPhoto(Photos + "chelsea.png");
  vtkSmartPointer<vtkImageData> image = measures::ToVTK(photo);
  vtkNew<vtkSaliencyMap> paper;
  paper->SetInputData(image);
  paper->SetModelToItti1998();
  paper->SetNormalizationToGlobal1998();
  paper->Update();
  vtkNew<vtkSaliencyMap> cues;
  cues->SetInputData(image);
  cues->SetNormalizationToGlobal1998();
  cues->Update();
  EXPECT_EQ(paper->GetOutput()->GetPointData()->GetArray("FaceAttention"), nullptr);
  EXPECT_EQ(paper->GetOutput()->GetPointData()->GetArray("CenterPrior"), nullptr);
  // The cues model's IttiSaliency is the paper model's Saliency, bit for bit.
  const cv::Mat a = measures::MapOf(paper->GetOutput(), "Saliency");
  const cv::Mat b = measures::MapOf(cues->GetOutput(), "IttiSaliency");
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}
