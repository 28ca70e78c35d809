// SPDX-License-Identifier: BSD-3-Clause
// vtkLineIntegralConvolution as a VTK filter: pieces, threads, planes, types, bad input,
// and the baseline regression on the bundled flow example.
#include "AccentPencilTestHelpers.h"
#include "vtkLineIntegralConvolution.h"

#include "vtkCallbackCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

namespace t = accentpencil::testing;

namespace
{

/// A 2D image of n0 x n1 points in the plane with normal `normal`, vectors from f.
template <typename ArrayT = vtkFloatArray, typename F>
vtkSmartPointer<vtkImageData> MakeField(int n0, int n1, int normal, F f, int components = 3)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  int dims[3] = { n0, n1, 1 };
  if (normal == 1)
  {
    dims[1] = 1, dims[2] = n1;
  }
  else if (normal == 0)
  {
    dims[0] = 1, dims[1] = n0, dims[2] = n1;
  }
  image->SetDimensions(dims);
  vtkNew<ArrayT> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(components);
  v->SetNumberOfTuples(static_cast<vtkIdType>(n0) * n1);
  const int a0 = normal == 0 ? 1 : 0, a1 = normal == 2 ? 1 : 2;
  for (int j = 0; j < n1; ++j)
  {
    for (int i = 0; i < n0; ++i)
    {
      double u, w;
      f(i, j, u, w);
      double t[3] = { 0, 0, 0 };
      if (components == 2)
      {
        t[0] = u, t[1] = w;
      }
      else
      {
        t[a0] = u, t[a1] = w;
      }
      v->SetTuple(static_cast<vtkIdType>(j) * n0 + i, t);
    }
  }
  image->GetPointData()->AddArray(v);
  image->GetPointData()->SetActiveVectors("Velocity");
  return image;
}

void Swirl(int i, int j, double& u, double& w)
{
  const double x = i - 60.3, y = j - 41.7;
  u = -y + 0.3 * std::sin(0.1 * i);
  w = x;
}

vtkSmartPointer<vtkFloatArray> RunLIC(vtkImageData* image, vtkLineIntegralConvolution* lic)
{
  lic->SetInputData(image);
  lic->Update();
  return vtkFloatArray::SafeDownCast(lic->GetOutput()->GetPointData()->GetArray("LIC"));
}

/// Every value of `actual` equals the same value of `expected`, bit for bit.
void ExpectSameValues(vtkFloatArray* actual, vtkFloatArray* expected, const std::string& what = "")
{
  ASSERT_NE(actual, nullptr) << what;
  ASSERT_EQ(actual->GetNumberOfTuples(), expected->GetNumberOfTuples()) << what;
  for (vtkIdType i = 0; i < actual->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(actual->GetValue(i), expected->GetValue(i)) << what << " at " << i;
  }
}

void ExpectPiecesEqualWhole(vtkImageData* image, vtkLineIntegralConvolution* lic)
{
  SCOPED_TRACE(std::string("algorithm ") + std::to_string(lic->GetAlgorithm()) + ", iterations " +
    std::to_string(lic->GetNumberOfIterations()) + ", contrast " +
    std::to_string(lic->GetContrastEnhancement()));
  t::ExpectPiecesEqualWhole(image, lic, "LIC", "Velocity");
}

} // namespace

TEST(LineIntegralConvolution, AddsTheLICArrayAndKeepsTheInputArrays)
{
  auto image = MakeField(120, 84, 2, Swirl);
  vtkNew<vtkLineIntegralConvolution> lic;
  auto out = RunLIC(image, lic);
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->GetNumberOfTuples(), 120 * 84);
  EXPECT_NE(lic->GetOutput()->GetPointData()->GetArray("Velocity"), nullptr);
  EXPECT_STREQ(lic->GetOutput()->GetPointData()->GetScalars()->GetName(), "LIC");
  double range[2];
  out->GetRange(range);
  EXPECT_GE(range[0], 0.0);
  EXPECT_LE(range[1], 1.0);
  lic->SetOutputArrayName("Streaks");
  lic->Update();
  EXPECT_NE(lic->GetOutput()->GetPointData()->GetArray("Streaks"), nullptr);
}

TEST(LineIntegralConvolution, PiecesEqualTheWhole)
{
  auto image = MakeField(120, 84, 2, Swirl);
  vtkNew<vtkLineIntegralConvolution> lic;
  ExpectPiecesEqualWhole(image, lic);
  lic->SetNumberOfIterations(2);
  lic->SetKernelShape(vtkLineIntegralConvolution::HANN);
  lic->SetVectorMode(vtkLineIntegralConvolution::ORIENTATION);
  ExpectPiecesEqualWhole(image, lic);
  vtkNew<vtkLineIntegralConvolution> fast;
  fast->SetAlgorithm(vtkLineIntegralConvolution::STREAMLINE_REUSE);
  ExpectPiecesEqualWhole(image, fast);
  fast->SetNumberOfIterations(2);
  ExpectPiecesEqualWhole(image, fast);
  // Global settings ask for the whole extent and still hand out the right piece.
  vtkNew<vtkLineIntegralConvolution> global;
  global->SetContrastEnhancement(vtkLineIntegralConvolution::HISTOGRAM_EQUALIZATION);
  global->SetBoundary(vtkLineIntegralConvolution::PERIODIC);
  ExpectPiecesEqualWhole(image, global);
}

TEST(LineIntegralConvolution, WorksInTheXZAndYZPlanes)
{
  auto xy = MakeField(90, 70, 2, Swirl);
  vtkNew<vtkLineIntegralConvolution> lic;
  vtkNew<vtkFloatArray> reference;
  reference->DeepCopy(RunLIC(xy, lic));
  for (int normal : { 1, 0 })
  {
    auto image = MakeField(90, 70, normal, Swirl);
    vtkNew<vtkLineIntegralConvolution> other;
    ExpectSameValues(RunLIC(image, other), reference, "normal " + std::to_string(normal));
    ExpectPiecesEqualWhole(image, other);
  }
}

TEST(LineIntegralConvolution, ThreadCountDoesNotChangeThePicture)
{
  auto image = MakeField(150, 110, 2, Swirl);
  for (int algorithm : { 0, 1 })
  {
    vtkNew<vtkLineIntegralConvolution> one, two;
    one->SetAlgorithm(algorithm);
    two->SetAlgorithm(algorithm);
    one->SetNumberOfThreads(1);
    two->SetNumberOfThreads(2);
    ExpectSameValues(RunLIC(image, one), RunLIC(image, two), "1 vs 2 threads");
  }
}

TEST(LineIntegralConvolution, SameSeedSamePictureOtherSeedOther)
{
  auto image = MakeField(64, 64, 2, Swirl);
  vtkNew<vtkLineIntegralConvolution> a, b;
  vtkNew<vtkFloatArray> first;
  first->DeepCopy(RunLIC(image, a));
  auto again = RunLIC(image, b);
  b->SetSeed(2);
  b->Update();
  auto other = vtkFloatArray::SafeDownCast(b->GetOutput()->GetPointData()->GetArray("LIC"));
  double same = 0, diff = 0;
  for (vtkIdType i = 0; i < first->GetNumberOfTuples(); ++i)
  {
    same += std::abs(first->GetValue(i) - again->GetValue(i));
  }
  for (vtkIdType i = 0; i < first->GetNumberOfTuples(); ++i)
  {
    diff += std::abs(first->GetValue(i) - other->GetValue(i));
  }
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(diff, 0.01 * first->GetNumberOfTuples());
}

TEST(LineIntegralConvolution, ScalarTypesAndTwoComponentArraysGiveTheSamePicture)
{
  auto f = [](int i, int j, double& u, double& w)
  {
    u = (i % 7) - 3;
    w = (j % 5) - 2 + 1;
  };
  vtkNew<vtkLineIntegralConvolution> lic;
  vtkNew<vtkFloatArray> reference;
  reference->DeepCopy(RunLIC(MakeField<vtkFloatArray>(50, 40, 2, f), lic));
  std::vector<vtkSmartPointer<vtkImageData>> variants = { MakeField<vtkDoubleArray>(50, 40, 2, f),
    MakeField<vtkShortArray>(50, 40, 2, f), MakeField<vtkFloatArray>(50, 40, 2, f, 2) };
  for (auto& image : variants)
  {
    vtkNew<vtkLineIntegralConvolution> other;
    // By name: a 2-component array cannot be the active vectors.
    other->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
    ExpectSameValues(
      RunLIC(image, other), reference, image->GetPointData()->GetArray(0)->GetClassName());
  }
}

TEST(LineIntegralConvolution, VectorsBeyondFloatRangeKeepTheirDirection)
{
  // Double vectors of 1e300 and 1e-300 (far outside float) draw the picture of the same
  // field at unit scale: only the direction counts when the LIC normalizes.
  vtkNew<vtkLineIntegralConvolution> lic;
  vtkNew<vtkFloatArray> reference;
  reference->DeepCopy(RunLIC(MakeField<vtkDoubleArray>(120, 90, 2, Swirl), lic));
  for (double scale : { 1e300, 1e-300, 1e39 })
  {
    auto scaled = MakeField<vtkDoubleArray>(120, 90, 2,
      [scale](int i, int j, double& u, double& w)
      {
        Swirl(i, j, u, w);
        u *= scale, w *= scale;
      });
    vtkNew<vtkLineIntegralConvolution> other;
    auto messages = t::RecordErrors(other);
    vtkFloatArray* out = RunLIC(scaled, other);
    ASSERT_NE(out, nullptr);
    double worst = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfTuples(); ++i)
    {
      worst = std::max(worst, std::fabs(double(out->GetValue(i)) - reference->GetValue(i)));
    }
    EXPECT_LT(worst, 1e-3) << "scale " << scale;
    EXPECT_EQ(messages->Warnings + messages->Errors, "") << "scale " << scale;
  }
}

TEST(LineIntegralConvolution, UnnormalizedVectorsTooLongWarn)
{
  // With NormalizeVectors off a step moves |v| pixels: vectors beyond float are lost,
  // and vectors that cross the image in one step leave their pixels unsmoothed. Both
  // are said, not drawn silently; ordinary speeds say nothing.
  const std::pair<double, const char*> cases[] = { { 1e40, "longer than a float holds" },
    { 1e20, "leave the image in one step" }, { 0.5, "" } };
  for (const auto& c : cases)
  {
    const double scale = c.first;
    auto field = MakeField<vtkDoubleArray>(80, 60, 2,
      [scale](int, int, double& u, double& w)
      {
        u = scale;
        w = 0.0;
      });
    vtkNew<vtkLineIntegralConvolution> lic;
    lic->SetNormalizeVectors(false);
    auto messages = t::RecordErrors(lic);
    ASSERT_NE(RunLIC(field, lic), nullptr);
    if (*c.second)
    {
      EXPECT_NE(messages->Warnings.find(c.second), std::string::npos)
        << scale << ": " << messages->Warnings;
    }
    else
    {
      EXPECT_EQ(messages->Warnings, "") << scale;
    }
  }
}

TEST(LineIntegralConvolution, SpacingIsRespected)
{
  // World vectors (1, 2) on spacing (1, 2) are the index vectors (1, 1).
  auto world = MakeField(60, 60, 2, [](int, int, double& u, double& w) { u = 1, w = 2; });
  world->SetSpacing(1, 2, 1);
  auto index = MakeField(60, 60, 2, [](int, int, double& u, double& w) { u = 1, w = 1; });
  vtkNew<vtkLineIntegralConvolution> a, b;
  ExpectSameValues(RunLIC(world, a), RunLIC(index, b), "spacing");
}

TEST(LineIntegralConvolution, TextureInputIsConvolved)
{
  auto image = MakeField(40, 30, 2, Swirl);
  vtkNew<vtkImageData> texture;
  texture->SetDimensions(40, 30, 1);
  vtkNew<vtkFloatArray> constant;
  constant->SetName("Paper");
  constant->SetNumberOfTuples(40 * 30);
  constant->Fill(0.25f);
  texture->GetPointData()->SetScalars(constant);
  vtkNew<vtkLineIntegralConvolution> lic;
  lic->SetInputData(image);
  lic->SetInputData(1, texture);
  lic->Update();
  vtkDataArray* out = lic->GetOutput()->GetPointData()->GetArray("LIC");
  double range[2];
  out->GetRange(range);
  EXPECT_NEAR(range[0], 0.25, 1e-6);
  EXPECT_NEAR(range[1], 0.25, 1e-6);

  // A texture on another extent is refused with a clear error.
  vtkNew<vtkImageData> small;
  small->SetDimensions(20, 30, 1);
  vtkNew<vtkFloatArray> s;
  s->SetNumberOfTuples(20 * 30);
  s->Fill(0.f);
  small->GetPointData()->SetScalars(s);
  vtkNew<vtkLineIntegralConvolution> bad;
  auto errors = t::RecordErrors(bad);
  bad->SetInputData(image);
  bad->SetInputData(1, small);
  bad->Update();
  EXPECT_NE(errors->Errors.find("same extent"), std::string::npos) << errors->Errors;
}

TEST(LineIntegralConvolution, ColourTextureGivesEachChannelItsOwnLIC)
{
  // A photograph's RGB bytes as the texture: the output has three components, each, bit
  // for bit, the LIC of that channel alone (the channels share the streamlines).
  vtkSmartPointer<vtkImageData> photo = t::ReadPhotograph("coffee.png");
  ASSERT_NE(photo, nullptr);
  int dims[3];
  photo->GetDimensions(dims);
  auto image = MakeField(dims[0], dims[1], 2, Swirl);
  ASSERT_TRUE(std::equal(photo->GetExtent(), photo->GetExtent() + 6, image->GetExtent()));
  vtkDataArray* rgb = photo->GetPointData()->GetScalars();
  ASSERT_EQ(rgb->GetNumberOfComponents(), 3);
  vtkNew<vtkLineIntegralConvolution> lic;
  lic->SetInputData(1, photo);
  vtkSmartPointer<vtkFloatArray> out = RunLIC(image, lic);
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(out->GetNumberOfComponents(), 3);
  ASSERT_EQ(out->GetNumberOfTuples(), rgb->GetNumberOfTuples());
  std::vector<std::vector<float>> channels(3);
  for (int c = 0; c < 3; ++c)
  {
    vtkNew<vtkImageData> channel;
    channel->SetDimensions(dims);
    vtkNew<vtkUnsignedCharArray> bytes;
    bytes->SetName("Channel");
    bytes->SetNumberOfTuples(rgb->GetNumberOfTuples());
    for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
    {
      bytes->SetValue(i, static_cast<unsigned char>(rgb->GetComponent(i, c)));
    }
    channel->GetPointData()->SetScalars(bytes);
    vtkNew<vtkLineIntegralConvolution> alone;
    alone->SetInputData(1, channel);
    vtkSmartPointer<vtkFloatArray> one = RunLIC(image, alone);
    ASSERT_NE(one, nullptr);
    ASSERT_EQ(one->GetNumberOfComponents(), 1);
    for (vtkIdType i = 0; i < one->GetNumberOfTuples(); ++i)
    {
      const float together = out->GetTypedComponent(i, c), separate = one->GetValue(i);
      ASSERT_EQ(std::memcmp(&together, &separate, sizeof(float)), 0)
        << "channel " << c << ", pixel " << i;
    }
    channels[c].assign(one->GetPointer(0), one->GetPointer(0) + one->GetNumberOfTuples());
  }
  // The channels differ (a coffee cup on a red-brown table), so the test could fail.
  EXPECT_NE(channels[0], channels[2]);

  // Five components are more than one LIC convolves together: a clear error, no output.
  vtkNew<vtkImageData> wide;
  wide->SetDimensions(dims);
  vtkNew<vtkFloatArray> five;
  five->SetName("Five");
  five->SetNumberOfComponents(5);
  five->SetNumberOfTuples(rgb->GetNumberOfTuples());
  five->Fill(0.5f);
  wide->GetPointData()->SetScalars(five);
  vtkNew<vtkLineIntegralConvolution> bad;
  auto errors = t::RecordErrors(bad);
  bad->SetInputData(image);
  bad->SetInputData(1, wide);
  bad->Update();
  EXPECT_NE(errors->Errors.find("5 components; it must have 1 to 4"), std::string::npos)
    << errors->Errors;
  EXPECT_EQ(bad->GetOutput()->GetPointData()->GetArray("LIC"), nullptr);
}

TEST(LineIntegralConvolution, BadInputGivesAClearErrorNotACrash)
{
  struct Case
  {
    const char* what;
    vtkSmartPointer<vtkImageData> image;
    const char* expected; // in the error text; nullptr: no error, a defined output
  };
  std::vector<Case> cases;
  {
    auto noVectors = vtkSmartPointer<vtkImageData>::New();
    noVectors->SetDimensions(10, 10, 1);
    cases.push_back({ "no vector array", noVectors, "No vector array" });
  }
  {
    auto scalar = vtkSmartPointer<vtkImageData>::New();
    scalar->SetDimensions(10, 10, 1);
    vtkNew<vtkFloatArray> a;
    a->SetName("Velocity");
    a->SetNumberOfTuples(100);
    a->Fill(1);
    scalar->GetPointData()->AddArray(a);
    cases.push_back({ "1-component array", scalar, "1 component" });
  }
  {
    auto volume = vtkSmartPointer<vtkImageData>::New();
    volume->SetDimensions(8, 8, 8);
    vtkNew<vtkFloatArray> a;
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(512);
    a->Fill(1);
    a->SetName("Velocity");
    volume->GetPointData()->AddArray(a);
    cases.push_back({ "3D volume", volume, "3D volume" });
  }
  cases.push_back({ "empty image", vtkSmartPointer<vtkImageData>::New(), nullptr });
  cases.push_back({ "1x1 image",
    MakeField(1, 1, 2, [](int, int, double& u, double& w) { u = 1, w = 0; }), nullptr });
  cases.push_back({ "1xN image",
    MakeField(1, 9, 2, [](int, int, double& u, double& w) { u = 0, w = 1; }), nullptr });
  cases.push_back({ "NaN and infinite vectors",
    MakeField(30, 30, 2,
      [](int i, int j, double& u, double& w)
      {
        u = (i + j) % 3 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
        w = (i * j) % 4 ? std::numeric_limits<double>::infinity() : 0.0;
      }),
    nullptr });
  cases.push_back({ "zero vectors",
    MakeField(30, 30, 2, [](int, int, double& u, double& w) { u = w = 0; }), nullptr });
  for (const Case& c : cases)
  {
    vtkNew<vtkLineIntegralConvolution> lic;
    auto errors = t::RecordErrors(lic);
    lic->SetInputData(c.image);
    lic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
    lic->Update();
    if (c.expected)
    {
      EXPECT_NE(errors->Errors.find(c.expected), std::string::npos)
        << c.what << ": " << errors->Errors;
      continue;
    }
    EXPECT_EQ(errors->Errors, "") << c.what;
    vtkImageData* out = lic->GetOutput();
    EXPECT_EQ(out->GetNumberOfPoints(), c.image->GetNumberOfPoints()) << c.what;
    if (out->GetNumberOfPoints() > 0)
    {
      vtkDataArray* a = out->GetPointData()->GetArray("LIC");
      ASSERT_NE(a, nullptr) << c.what;
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      {
        ASSERT_TRUE(std::isfinite(a->GetComponent(i, 0))) << c.what;
      }
    }
  }
}

TEST(LineIntegralConvolution, AbortLeavesNoHalfPictureAndRunsWholeWhenModified)
{
  auto image = MakeField(400, 300, 2, Swirl);
  vtkNew<vtkLineIntegralConvolution> lic;
  lic->SetKernelHalfLength(30);
  auto whole = RunLIC(image, lic);
  ASSERT_NE(whole, nullptr);
  vtkNew<vtkFloatArray> reference;
  reference->DeepCopy(whole);
  lic->Modified();
  t::AbortAt when{ 0.01 };
  when.Below = 0.999; // the executive's final report
  const unsigned long tag = lic->AddObserver(vtkCommand::ProgressEvent, t::AbortWhenPast(when));
  auto errors = t::RecordErrors(lic);
  lic->Update();
  ASSERT_GT(when.AbortedAt, 0.0) << "the LIC reported no progress inside its loop";
  EXPECT_EQ(when.MaxBeforeEnd, when.AbortedAt) << "the LIC ran on after the abort";
  EXPECT_EQ(lic->GetOutput()->GetPointData()->GetNumberOfArrays(), 0)
    << "an aborted LIC left a half picture";
  EXPECT_TRUE(errors->Errors.empty()) << errors->Errors;
  lic->RemoveObserver(tag);
  // As any VTK 9.2 filter, the aborted output stands until something changes (in
  // ParaView, the plugin lights Apply up); not at once, in the same update.
  lic->Update();
  EXPECT_EQ(lic->GetOutput()->GetPointData()->GetNumberOfArrays(), 0)
    << "the aborted LIC ran again by itself";
  lic->Modified();
  lic->Update();
  vtkDataArray* again = lic->GetOutput()->GetPointData()->GetArray("LIC");
  ASSERT_NE(again, nullptr);
  ASSERT_EQ(again->GetNumberOfTuples(), reference->GetNumberOfTuples());
  for (vtkIdType i = 0; i < again->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(again->GetComponent(i, 0), reference->GetComponent(i, 0)) << "pixel " << i;
  }
  // An abort asked while idle (ParaView's Abort reaches every filter) stops nothing.
  lic->SetAbortExecute(1);
  lic->Modified();
  lic->Update();
  EXPECT_NE(lic->GetOutput()->GetPointData()->GetArray("LIC"), nullptr)
    << "a stale abort flag stopped the next run";
}

TEST(LineIntegralConvolution, FlowExampleMatchesItsBaseline)
{
  vtkNew<vtkXMLImageDataReader> reader;
  const std::string path = t::SourceDirectory() + "/Data/Flow/vortex_street.vti";
  reader->SetFileName(path.c_str());
  vtkNew<vtkLineIntegralConvolution> lic;
  lic->SetInputConnection(reader->GetOutputPort());
  lic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  lic->SetKernelHalfLength(20);
  lic->SetContrastEnhancement(vtkLineIntegralConvolution::HISTOGRAM_EQUALIZATION);
  lic->Update();
  ASSERT_EQ(lic->GetOutput()->GetNumberOfPoints(), 384 * 192);
  EXPECT_TRUE(t::CompareWithBaseline("LIC_vortex_street", lic->GetOutput(), "LIC"));
  lic->SetAlgorithm(vtkLineIntegralConvolution::STREAMLINE_REUSE);
  lic->Update();
  EXPECT_TRUE(t::CompareWithBaseline("LIC_vortex_street_reuse", lic->GetOutput(), "LIC"));
}
