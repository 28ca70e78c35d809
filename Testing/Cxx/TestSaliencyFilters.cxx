// SPDX-License-Identifier: BSD-3-Clause
// vtkSaliencyMap and vtkDrawMap as VTK filters: photographs, types, pieces, focus, bad
// input, baselines.
#include "AccentPencilTestHelpers.h"
#include "vtkDrawMap.h"
#include "vtkSaliencyMap.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace t = accentpencil::testing;

namespace
{

/// The index of the maximum of `array` as (i, j).
std::pair<int, int> ArgMax(vtkImageData* image, const char* array)
{
  vtkDataArray* a = image->GetPointData()->GetArray(array);
  vtkIdType best = 0;
  for (vtkIdType i = 1; i < a->GetNumberOfTuples(); ++i)
  {
    if (a->GetComponent(i, 0) > a->GetComponent(best, 0))
    {
      best = i;
    }
  }
  const int w = image->GetDimensions()[0];
  return { static_cast<int>(best % w), static_cast<int>(best / w) };
}

vtkSmartPointer<vtkImageData> Photograph(int w, int h, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("PNGImage");
  rgb->SetNumberOfComponents(components);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      for (int c = 0; c < components; ++c)
      {
        // A red disk on a grey, gently textured ground.
        const bool disk = (i - w / 3) * (i - w / 3) + (j - h / 2) * (j - h / 2) < 100;
        const int ground = 90 + (i * 7 + j * 13) % 20;
        rgb->SetTypedComponent(static_cast<vtkIdType>(j) * w + i, c,
          disk ? (c == 0 ? 220 : 30) : static_cast<unsigned char>(ground));
      }
  image->GetPointData()->SetScalars(rgb);
  return image;
}

} // namespace

TEST(SaliencyMap, PhotographMatchesItsBaselines)
{
  auto photo = t::ReadPhotograph("chelsea.png");
  vtkNew<vtkSaliencyMap> saliency;
  saliency->SetInputData(photo);
  saliency->ConspicuityMapsOn();
  vtkNew<vtkDrawMap> drawMap;
  drawMap->SetInputConnection(saliency->GetOutputPort());
  drawMap->Update();
  vtkImageData* out = drawMap->GetOutput();
  for (const char* name :
    { "Saliency", "DrawMap", "IntensityConspicuity", "ColorConspicuity", "OrientationConspicuity" })
  {
    vtkDataArray* a = out->GetPointData()->GetArray(name);
    ASSERT_NE(a, nullptr) << name;
    double range[2];
    a->GetRange(range);
    EXPECT_GE(range[0], 0.0) << name;
    EXPECT_LE(range[1], 1.0) << name;
  }
  EXPECT_NE(out->GetPointData()->GetArray("PNGImage"), nullptr) << "input arrays are kept";
  auto* channels =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("SaliencyChannels"));
  ASSERT_NE(channels, nullptr);
  EXPECT_EQ(channels->GetValue(0), "intensity color orientation");
  EXPECT_TRUE(t::CompareWithBaseline("Saliency_chelsea", out, "Saliency"));
  EXPECT_TRUE(t::CompareWithBaseline("DrawMap_chelsea", out, "DrawMap"));
}

TEST(SaliencyMap, GreyPhotographSkipsColourAndSaysSo)
{
  auto photo = t::ReadPhotograph("camera.png");
  ASSERT_EQ(photo->GetPointData()->GetScalars()->GetNumberOfComponents(), 1);
  vtkNew<vtkSaliencyMap> saliency;
  saliency->SetInputData(photo);
  saliency->ConspicuityMapsOn();
  saliency->Update();
  auto* channels = vtkStringArray::SafeDownCast(
    saliency->GetOutput()->GetFieldData()->GetAbstractArray("SaliencyChannels"));
  ASSERT_NE(channels, nullptr);
  EXPECT_EQ(channels->GetValue(0), "intensity orientation");
  double range[2];
  saliency->GetOutput()->GetPointData()->GetArray("ColorConspicuity")->GetRange(range);
  EXPECT_EQ(range[1], 0.0);
  saliency->GetOutput()->GetPointData()->GetArray("Saliency")->GetRange(range);
  EXPECT_EQ(range[1], 1.0f);
}

TEST(SaliencyMap, ScalarTypesAndAlphaGiveTheSameMap)
{
  auto rgb = Photograph(200, 150, 3);
  vtkNew<vtkSaliencyMap> reference;
  reference->SetInputData(rgb);
  reference->Update();
  vtkDataArray* expected = reference->GetOutput()->GetPointData()->GetArray("Saliency");

  // unsigned short with the same picture (x 257 = 65535 / 255), and RGBA.
  auto wide = vtkSmartPointer<vtkImageData>::New();
  wide->SetDimensions(200, 150, 1);
  vtkNew<vtkUnsignedShortArray> us;
  us->SetNumberOfComponents(3);
  us->SetNumberOfTuples(200 * 150);
  auto rgba = Photograph(200, 150, 4);
  vtkDataArray* src = rgb->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < src->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 3; ++c)
      us->SetTypedComponent(i, c, static_cast<unsigned short>(src->GetComponent(i, c) * 257));
  wide->GetPointData()->SetScalars(us);
  for (vtkImageData* image : { wide.GetPointer(), rgba.GetPointer() })
  {
    vtkNew<vtkSaliencyMap> other;
    other->SetInputData(image);
    other->Update();
    vtkDataArray* got = other->GetOutput()->GetPointData()->GetArray("Saliency");
    ASSERT_NE(got, nullptr);
    double maxDiff = 0;
    for (vtkIdType i = 0; i < got->GetNumberOfTuples(); ++i)
    {
      maxDiff = std::max(maxDiff, std::abs(got->GetComponent(i, 0) - expected->GetComponent(i, 0)));
    }
    EXPECT_LT(maxDiff, 1e-4);
  }
}

TEST(SaliencyMap, PiecesEqualTheWhole)
{
  auto photo = Photograph(240, 180, 3);
  vtkNew<vtkSaliencyMap> saliency;
  t::ExpectPiecesEqualWhole(photo, saliency, "Saliency", "PNGImage");
  // The Draw Map on its own input: a saliency-like array.
  vtkNew<vtkSaliencyMap> first;
  first->SetInputData(photo);
  first->Update();
  vtkNew<vtkImageData> withSaliency;
  withSaliency->DeepCopy(first->GetOutput());
  vtkNew<vtkDrawMap> drawMap;
  t::ExpectPiecesEqualWhole(withSaliency, drawMap, "DrawMap", "Saliency");
}

TEST(DrawMap, UserFocusMovesTheMaximum)
{
  auto photo = Photograph(240, 180, 3);
  photo->SetSpacing(0.5, 0.5, 1);
  photo->SetOrigin(10, 20, 0);
  vtkNew<vtkSaliencyMap> saliency;
  saliency->SetInputData(photo);
  vtkNew<vtkDrawMap> drawMap;
  drawMap->SetInputConnection(saliency->GetOutputPort());
  drawMap->SetDetailMappingToLinear(); // one maximum (the plateau has many; checked below)
  drawMap->Update();
  const auto natural = ArgMax(drawMap->GetOutput(), "DrawMap");
  EXPECT_LT(std::abs(natural.first - 80), 30) << "the red disk at (80, 90) draws the eye";

  // Focus on the far right at pixel (200, 40): world (10 + 0.5 * 200, 20 + 0.5 * 40).
  drawMap->SetFocusPoint(110, 40, 0);
  drawMap->SetFocusRadius(5); // 10 pixels
  drawMap->SetFocusMode(vtkDrawMap::REPLACE);
  drawMap->Update();
  const auto replaced = ArgMax(drawMap->GetOutput(), "DrawMap");
  EXPECT_NEAR(replaced.first, 200, 3);
  EXPECT_NEAR(replaced.second, 40, 3);
  drawMap->SetFocusMode(vtkDrawMap::BLEND);
  drawMap->SetFocusWeight(0.8);
  drawMap->Update();
  const auto blended = ArgMax(drawMap->GetOutput(), "DrawMap");
  EXPECT_GT(blended.first, natural.first + 60);
  // With the plateau the focus point is drawn in full detail and the far corner omitted.
  drawMap->SetFocusMode(vtkDrawMap::REPLACE);
  drawMap->SetDetailMappingToPlateau();
  drawMap->Update();
  vtkDataArray* plateau = drawMap->GetOutput()->GetPointData()->GetArray("DrawMap");
  EXPECT_EQ(plateau->GetComponent(40 * 240 + 200, 0), 1.0);
  EXPECT_EQ(plateau->GetComponent(179 * 240 + 0, 0), 0.0);

  // A mask array does the same.
  vtkNew<vtkFloatArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(240 * 180);
  for (vtkIdType i = 0; i < mask->GetNumberOfTuples(); ++i)
  {
    mask->SetValue(i, (i % 240) < 30 && (i / 240) > 140 ? 1.f : 0.f);
  }
  photo->GetPointData()->AddArray(mask);
  vtkNew<vtkDrawMap> masked;
  masked->SetInputConnection(saliency->GetOutputPort());
  saliency->Modified();
  masked->SetFocusMode(vtkDrawMap::REPLACE);
  masked->SetDetailMappingToLinear();
  masked->SetFocusMaskArrayName("Mask");
  masked->Update();
  const auto fromMask = ArgMax(masked->GetOutput(), "DrawMap");
  EXPECT_LT(fromMask.first, 40);
  EXPECT_GT(fromMask.second, 130);
}

TEST(SaliencyMap, BadInputGivesAClearErrorNotACrash)
{
  {
    vtkNew<vtkImageData> noArray;
    noArray->SetDimensions(10, 10, 1);
    vtkNew<vtkSaliencyMap> s;
    auto errors = t::RecordErrors(s);
    s->SetInputData(noArray);
    s->Update();
    EXPECT_NE(errors->Errors.find("No image array"), std::string::npos) << errors->Errors;
  }
  {
    vtkNew<vtkImageData> volume;
    volume->SetDimensions(8, 8, 8);
    vtkNew<vtkUnsignedCharArray> a;
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(512);
    a->Fill(1);
    volume->GetPointData()->SetScalars(a);
    vtkNew<vtkSaliencyMap> s;
    auto errors = t::RecordErrors(s);
    s->SetInputData(volume);
    s->Update();
    EXPECT_NE(errors->Errors.find("3D volume"), std::string::npos) << errors->Errors;
  }
  {
    vtkNew<vtkImageData> five;
    five->SetDimensions(10, 10, 1);
    vtkNew<vtkFloatArray> a;
    a->SetName("five");
    a->SetNumberOfComponents(5);
    a->SetNumberOfTuples(100);
    a->Fill(1);
    five->GetPointData()->AddArray(a);
    vtkNew<vtkSaliencyMap> s;
    auto errors = t::RecordErrors(s);
    s->SetInputData(five);
    s->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "five");
    s->Update();
    EXPECT_NE(errors->Errors.find("5 component"), std::string::npos) << errors->Errors;
  }
  for (int n : { 1, 2, 5 })
  {
    auto tiny = Photograph(n, n, 3);
    vtkNew<vtkSaliencyMap> s;
    auto errors = t::RecordErrors(s);
    s->SetInputData(tiny);
    s->Update();
    EXPECT_EQ(errors->Errors, "") << n;
    EXPECT_NE(errors->Warnings.find("too small"), std::string::npos) << n;
    vtkDataArray* out = s->GetOutput()->GetPointData()->GetArray("Saliency");
    ASSERT_NE(out, nullptr) << n;
    EXPECT_EQ(out->GetNumberOfTuples(), n * n);
  }
  {
    auto nan = vtkSmartPointer<vtkImageData>::New();
    nan->SetDimensions(64, 48, 1);
    vtkNew<vtkDoubleArray> a;
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(64 * 48);
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      for (int c = 0; c < 3; ++c)
        a->SetComponent(
          i, c, i % 17 ? 0.3 + 0.001 * (i % 64) : std::numeric_limits<double>::quiet_NaN());
    nan->GetPointData()->SetScalars(a);
    vtkNew<vtkSaliencyMap> s;
    auto errors = t::RecordErrors(s);
    s->SetInputData(nan);
    s->Update();
    EXPECT_NE(errors->Warnings.find("non-finite"), std::string::npos) << errors->Warnings;
    vtkDataArray* out = s->GetOutput()->GetPointData()->GetArray("Saliency");
    ASSERT_NE(out, nullptr);
    for (vtkIdType i = 0; i < out->GetNumberOfTuples(); ++i)
    {
      ASSERT_TRUE(std::isfinite(out->GetComponent(i, 0)));
    }
  }
  {
    auto photo = Photograph(40, 30, 3);
    vtkNew<vtkDrawMap> d;
    auto errors = t::RecordErrors(d);
    d->SetInputData(photo);
    d->Update();
    EXPECT_NE(errors->Errors.find("No saliency array"), std::string::npos) << errors->Errors;
  }
}
