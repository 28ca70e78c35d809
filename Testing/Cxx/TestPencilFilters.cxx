// SPDX-License-Identifier: BSD-3-Clause
// The pencil stages and vtkAccentedPencilDrawing as VTK filters: baselines, the
// accentuation metric, determinism, pieces, bad input.
#include "AccentPencilTestHelpers.h"
#include "vtkAccentedPencilDrawing.h"
#include "vtkDrawMap.h"
#include "vtkGaborOrientationField.h"
#include "vtkMultiResolutionImage.h"
#include "vtkPencilComposite.h"
#include "vtkPencilEdges.h"
#include "vtkPencilStrokes.h"
#include "vtkSaliencyMap.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace t = accentpencil::testing;

namespace
{

vtkSmartPointer<vtkImageData> Draw(vtkImageData* photo, bool uniform, int seed = 1)
{
  vtkNew<vtkAccentedPencilDrawing> drawing;
  drawing->SetInputData(photo);
  drawing->SetUniform(uniform);
  drawing->SetSeed(seed);
  drawing->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(drawing->GetOutput());
  return out;
}

} // namespace

TEST(AccentedPencilDrawing, EveryStageMatchesItsBaseline)
{
  auto photo = t::ReadPhotograph("chelsea.png");
  auto drawing = Draw(photo, false);
  for (const char* name : { "Saliency", "DrawMap", "Orientation", "MultiResolution", "Edges",
         "Strokes", "Pencil", "PencilRGB" })
  {
    ASSERT_NE(drawing->GetPointData()->GetArray(name), nullptr) << name;
  }
  // The field as a picture: its angle (sign-free) over [0, 180) degrees.
  vtkDataArray* field = drawing->GetPointData()->GetArray("Orientation");
  vtkNew<vtkFloatArray> angle;
  angle->SetName("OrientationAngle");
  angle->SetNumberOfTuples(field->GetNumberOfTuples());
  for (vtkIdType i = 0; i < field->GetNumberOfTuples(); ++i)
  {
    double a = std::atan2(field->GetComponent(i, 1), field->GetComponent(i, 0));
    a = a < 0 ? a + M_PI : a;
    angle->SetValue(i, static_cast<float>(std::fmod(a, M_PI) / M_PI));
  }
  drawing->GetPointData()->AddArray(angle);
  EXPECT_TRUE(t::CompareWithBaseline("Orientation_chelsea", drawing, "OrientationAngle", 2, 0.01));
  EXPECT_TRUE(t::CompareWithBaseline("MultiResolution_chelsea", drawing, "MultiResolution"));
  EXPECT_TRUE(t::CompareWithBaseline("Edges_chelsea", drawing, "Edges"));
  EXPECT_TRUE(t::CompareWithBaseline("Strokes_chelsea", drawing, "Strokes"));
  EXPECT_TRUE(t::CompareWithBaseline("Pencil_chelsea", drawing, "Pencil"));
  auto uniform = Draw(photo, true);
  EXPECT_TRUE(t::CompareWithBaseline("Pencil_chelsea_uniform", uniform, "Pencil"));
}

// Accentuation against labelled subjects, not against the Draw Map it came from:
// Testing/Cxx/TestAttention.cxx.

TEST(AccentedPencilDrawing, SameSeedSameDrawingOtherSeedOther)
{
  auto photo = t::ReadPhotograph("coffee.png");
  auto a = Draw(photo, false, 5), b = Draw(photo, false, 5), c = Draw(photo, false, 6);
  vtkDataArray* pa = a->GetPointData()->GetArray("Pencil");
  vtkDataArray* pb = b->GetPointData()->GetArray("Pencil");
  vtkDataArray* pc = c->GetPointData()->GetArray("Pencil");
  double same = 0, other = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
  {
    same += std::abs(pa->GetComponent(i, 0) - pb->GetComponent(i, 0));
    other += std::abs(pa->GetComponent(i, 0) - pc->GetComponent(i, 0));
  }
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(other / pa->GetNumberOfTuples(), 0.005);
}

TEST(AccentedPencilDrawing, PiecesEqualTheWhole)
{
  auto photo = t::ReadPhotograph("chelsea.png");
  vtkNew<vtkAccentedPencilDrawing> drawing;
  t::ExpectPiecesEqualWhole(photo, drawing, "Pencil", "PNGImage");
}

TEST(PencilStages, BadInputGivesAClearErrorNotACrash)
{
  auto photo = t::ReadPhotograph("chelsea.png");
  // Each stage on the bare photograph: the arrays of earlier stages are missing.
  struct Case
  {
    vtkSmartPointer<vtkAlgorithm> Filter;
    const char* Expected;
  };
  std::vector<Case> cases = {
    { vtkSmartPointer<vtkGaborOrientationField>::New(), "No Draw Map array" },
    { vtkSmartPointer<vtkMultiResolutionImage>::New(), "No Draw Map array" },
    { vtkSmartPointer<vtkPencilEdges>::New(), "No multi-resolution image array" },
    { vtkSmartPointer<vtkPencilStrokes>::New(), "No Draw Map array" },
    { vtkSmartPointer<vtkPencilComposite>::New(), "No edge array" },
  };
  for (Case& c : cases)
  {
    auto errors = t::RecordErrors(c.Filter);
    c.Filter->SetInputDataObject(photo);
    c.Filter->Update();
    EXPECT_NE(errors->Errors.find(c.Expected), std::string::npos)
      << c.Filter->GetClassName() << ": " << errors->Errors;
  }
  // A wrong component count: a 1-component array as the orientation field.
  auto drawing = Draw(photo, false);
  vtkNew<vtkPencilEdges> edges;
  auto errors = t::RecordErrors(edges);
  edges->SetInputData(drawing);
  edges->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "DrawMap");
  edges->Update();
  EXPECT_NE(errors->Errors.find("needs 2 or 3"), std::string::npos) << errors->Errors;
}

TEST(AccentedPencilDrawing, TinyThinAndVolumeInputs)
{
  // Smaller than the pyramid needs, very thin, and 3D: defined output or a clear error.
  for (auto dims :
    { std::vector<int>{ 3, 3 }, std::vector<int>{ 9, 7 }, std::vector<int>{ 2000, 12 } })
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(dims[0], dims[1], 1);
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1]);
    for (vtkIdType i = 0; i < rgb->GetNumberOfValues(); ++i)
      rgb->SetValue(i, static_cast<unsigned char>((i * 37) % 256));
    image->GetPointData()->SetScalars(rgb);
    vtkNew<vtkAccentedPencilDrawing> drawing;
    auto errors = t::RecordErrors(drawing);
    drawing->SetInputData(image);
    drawing->Update();
    EXPECT_EQ(errors->Errors, "") << dims[0] << "x" << dims[1];
    vtkDataArray* pencil = drawing->GetOutput()->GetPointData()->GetArray("Pencil");
    ASSERT_NE(pencil, nullptr) << dims[0] << "x" << dims[1];
    for (vtkIdType i = 0; i < pencil->GetNumberOfTuples(); ++i)
    {
      ASSERT_TRUE(std::isfinite(pencil->GetComponent(i, 0)));
    }
  }
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(16, 16, 4);
  vtkNew<vtkUnsignedCharArray> grey;
  grey->SetNumberOfTuples(16 * 16 * 4);
  grey->Fill(100);
  volume->GetPointData()->SetScalars(grey);
  vtkNew<vtkAccentedPencilDrawing> drawing;
  auto errors = t::RecordErrors(drawing);
  drawing->SetInputData(volume);
  drawing->Update();
  EXPECT_NE(errors->Errors.find("3D volume"), std::string::npos) << errors->Errors;
}

TEST(AccentedPencilDrawing, ProgressNamesEachStageInOrder)
{
  // ParaView shows the progress text beside its bar: a user reads which stage runs.
  auto photo = t::ReadPhotograph("chelsea.png");
  vtkNew<vtkAccentedPencilDrawing> drawing;
  drawing->SetInputData(photo);
  std::vector<std::string> texts;
  double last = -1.0;
  bool monotone = true;
  vtkNew<vtkCallbackCommand> observer;
  struct Record
  {
    std::vector<std::string>* Texts;
    double* Last;
    bool* Monotone;
  } record{ &texts, &last, &monotone };
  observer->SetClientData(&record);
  observer->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      auto* r = static_cast<Record*>(client);
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      const char* text = algorithm->GetProgressText();
      if (text && (r->Texts->empty() || r->Texts->back() != text))
      {
        r->Texts->push_back(text);
      }
      *r->Monotone = *r->Monotone && algorithm->GetProgress() >= *r->Last - 1e-12;
      *r->Last = algorithm->GetProgress();
    });
  drawing->AddObserver(vtkCommand::ProgressEvent, observer);
  drawing->Update();
  const std::vector<std::string> expected = { "Pencil drawing: saliency map",
    "Pencil drawing: Draw Map", "Pencil drawing: orientation field",
    "Pencil drawing: multi-resolution image", "Pencil drawing: edges", "Pencil drawing: strokes",
    "Pencil drawing: composite" };
  EXPECT_EQ(texts, expected);
  EXPECT_TRUE(monotone);
  EXPECT_EQ(drawing->GetProgressText(), nullptr); // cleared once the drawing is done
}

TEST(AccentedPencilDrawing, AbortStopsInsideAStageLeavesNothingHalfAndDrawsWholeWhenModified)
{
  auto photo = t::ReadPhotograph("chelsea.png");
  const auto whole = Draw(photo, false);
  vtkNew<vtkAccentedPencilDrawing> drawing;
  drawing->SetInputData(photo);
  // Just past 0.55, the strokes have begun (0.55 .. 0.95 of the drawing's progress): the
  // abort must reach the LIC loop of the running stage, not wait for it to end.
  t::AbortAt when{ 0.551 };
  when.Below = 0.949; // the strokes' end (reported, ended early or not) and the composite
  auto observer = t::AbortWhenPast(when);
  const unsigned long tag = drawing->AddObserver(vtkCommand::ProgressEvent, observer);
  auto errors = t::RecordErrors(drawing);
  drawing->Update();
  ASSERT_GT(when.AbortedAt, 0.0);
  // Stopping inside the strokes: not one report of their layers' LICs after the abort.
  EXPECT_EQ(when.MaxBeforeEnd, when.AbortedAt) << "the strokes ran on after the abort";
  EXPECT_EQ(drawing->GetOutput()->GetPointData()->GetNumberOfArrays(), 0)
    << "an aborted drawing left half a drawing";
  EXPECT_TRUE(errors->Errors.empty()) << errors->Errors;

  // The aborted output stands until something changes (an abort is not a restart);
  // then the drawing is made in full, exactly as a run that was never aborted.
  drawing->RemoveObserver(tag);
  drawing->Update();
  EXPECT_EQ(drawing->GetOutput()->GetPointData()->GetNumberOfArrays(), 0)
    << "the aborted drawing ran again by itself";
  drawing->Modified();
  drawing->Update();
  vtkDataArray* again = drawing->GetOutput()->GetPointData()->GetArray("Pencil");
  vtkDataArray* reference = whole->GetPointData()->GetArray("Pencil");
  ASSERT_NE(again, nullptr);
  ASSERT_EQ(again->GetNumberOfTuples(), reference->GetNumberOfTuples());
  for (vtkIdType i = 0; i < again->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(again->GetComponent(i, 0), reference->GetComponent(i, 0)) << "pixel " << i;
  }
}

TEST(PencilStages, AbortedStrokesGiveNoStrokesAndNoError)
{
  auto photo = t::ReadPhotograph("chelsea.png");
  vtkNew<vtkSaliencyMap> saliency;
  saliency->SetInputData(photo);
  vtkNew<vtkDrawMap> drawMap;
  drawMap->SetInputConnection(saliency->GetOutputPort());
  vtkNew<vtkGaborOrientationField> field;
  field->SetInputConnection(drawMap->GetOutputPort());
  vtkNew<vtkPencilStrokes> strokes;
  strokes->SetInputConnection(field->GetOutputPort());
  t::AbortAt when{ 0.2 };
  auto observer = t::AbortWhenPast(when);
  strokes->AddObserver(vtkCommand::ProgressEvent, observer);
  auto errors = t::RecordErrors(strokes);
  strokes->Update();
  ASSERT_GT(when.AbortedAt, 0.0) << "the strokes reported no progress inside their loop";
  EXPECT_LT(when.AbortedAt, 1.0);
  EXPECT_EQ(strokes->GetOutput()->GetPointData()->GetArray("Strokes"), nullptr);
  EXPECT_TRUE(errors->Errors.empty()) << errors->Errors;
}

TEST(AccentedPencilDrawing, AStagesErrorReachesTheDrawingsObserversInItsOwnWords)
{
  // A paper texture that is a 3D volume fails inside the composite stage: the drawing's
  // ErrorEvent says so, not only that "a stage failed".
  auto photo = t::ReadPhotograph("chelsea.png");
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(8, 8, 8);
  volume->AllocateScalars(VTK_FLOAT, 1);
  vtkNew<vtkAccentedPencilDrawing> drawing;
  drawing->SetInputData(photo);
  drawing->SetInputData(1, volume);
  auto errors = t::RecordErrors(drawing);
  drawing->Update();
  EXPECT_EQ(drawing->GetOutput()->GetPointData()->GetArray("PencilRGB"), nullptr);
  EXPECT_NE(errors->Errors.find("Cannot draw: Cannot use the paper texture"), std::string::npos)
    << errors->Errors;
}

TEST(AccentedPencilDrawing, WithoutIntermediatesTheSameDrawingAndOnlyIt)
{
  // KeepIntermediates off (the command line's choice without --save-stages, for its
  // peak memory): the same pixels, and no stage arrays beside the drawing.
  auto photo = t::ReadPhotograph("chelsea.png");
  const auto whole = Draw(photo, false);
  vtkNew<vtkAccentedPencilDrawing> drawing;
  drawing->SetInputData(photo);
  drawing->KeepIntermediatesOff();
  auto errors = t::RecordErrors(drawing);
  drawing->Update();
  EXPECT_EQ(errors->Errors, "");
  vtkPointData* out = drawing->GetOutput()->GetPointData();
  for (const char* stage : { "Saliency", "DrawMap", "Orientation", "MultiResolution", "Edges",
         "Strokes", "IttiSaliency", "CenterPrior" })
  {
    EXPECT_EQ(out->GetArray(stage), nullptr) << stage;
  }
  ASSERT_NE(out->GetArray("PencilRGB"), nullptr);
  vtkDataArray* pencil = out->GetArray("Pencil");
  vtkDataArray* reference = whole->GetPointData()->GetArray("Pencil");
  ASSERT_NE(pencil, nullptr);
  ASSERT_EQ(pencil->GetNumberOfTuples(), reference->GetNumberOfTuples());
  for (vtkIdType i = 0; i < pencil->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(pencil->GetComponent(i, 0), reference->GetComponent(i, 0)) << "pixel " << i;
  }
}
