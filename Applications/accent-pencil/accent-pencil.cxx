// SPDX-License-Identifier: BSD-3-Clause
// accent-pencil: photograph in, accentuated pencil drawing out (Hata, Toyoura & Mao 2012).
// Run `accent-pencil --help` for the options.
#include "vtkAccentedPencilDrawing.h"
#include "vtkLineIntegralConvolution.h"
#include "vtkPhotographReader.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkImageWriter.h"
#include "vtkInformation.h"
#include "vtkJPEGWriter.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTIFFWriter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <malloc.h>
#include <map>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace
{

const char* Usage = R"(usage: accent-pencil INPUT -o OUTPUT [options]

Turns a photograph into an accentuated pencil drawing (Hata, Toyoura & Mao 2012): the
focus of attention (an Itti-Koch-Niebur saliency map, with faces and a centre prior by
default) is drawn with fine, dense strokes and crisp edges, the periphery with rough,
sparse ones.

INPUT    a photograph OpenCV decodes (PNG, JPEG, TIFF, BMP, WebP, PNM, ...)
OUTPUT   .png (default), .jpg/.jpeg or .tif/.tiff

options (defaults in brackets):
  -o, --output FILE         where to write the drawing (required)
  --uniform                 the unaccentuated drawing of Mao et al. 2001
  --attention MODEL         where the viewer looks: cues (the Itti map + faces + a centre
                            prior) or itti1998 (the paper's model exactly) [cues]
  --face-weight W           cues: weight of the faces found, 0 = none [1]
  --center-weight W         cues: weight of the centre prior, 0 = none [1]
  --detail MAPPING          how the Draw Map becomes the level of detail: plateau (the
                            most-attended share in full detail, the least-attended left
                            as paper, a smooth band between) or linear (the paper's) [plateau]
  --full-detail-share F     plateau: share of the picture in full detail [0.4]
  --omitted-share F         plateau: share of the picture left as paper [0.3]
  --depth N                 pyramid depth [3]
  --stroke-length L         stroke LIC half length, layer pixels [10]
  --edge-offset E           adaptive-threshold offset: more E, fewer edges [0.03]
  --edge-noise T            edge noise threshold [0.3]
  --edge-length L           edge LIC half length [6]
  --sigma-fraction F        Draw Map blur, fraction of the larger side [0.0833]
  --field-smoothing S       orientation smoothing, pixels [3]
  --contrast-top C          contrast at full resolution [1.5]
  --contrast-bottom C       contrast at the lowest layer [0.5]
  --focus X,Y,R             a focus spot at pixel (X, Y) (from the top left), radius R px
  --focus-mode MODE         blend or replace [blend when --focus is given]
  --focus-weight W          blend weight [0.5]
  --paper FILE              a paper texture image (tiled) instead of the procedural grain
  --paper-strength P        paper grain strength, 0..1 [0.15]
  --seed S                  seed of the dithering and the paper [1]
  --exact                   per-pixel LIC (about twice as slow; streamline reuse by default)
  --save-stages DIR         also write every intermediate as PNG into DIR (with the
                            attention cues: ittisaliency, faces, centerprior)
  --overwrite               allow the output to replace the input or the paper file
  --quiet                   no progress bar
  -h, --help                this text
)";

struct Options
{
  std::string Input, Output, Paper, StagesDir;
  bool Uniform = false, Exact = false, Quiet = false, Overwrite = false;
  std::map<std::string, double> Numbers;
  bool HasFocus = false;
  double Focus[3] = { 0, 0, 0 };
  std::string FocusMode;
  std::string Attention = "cues";
  std::string Detail = "plateau";
};

[[noreturn]] void Fail(int code, const std::string& message)
{
  std::fprintf(stderr, "accent-pencil: %s\n", message.c_str());
  if (code == 2)
  {
    std::fprintf(stderr, "Run 'accent-pencil --help' for the options.\n");
  }
  std::exit(code);
}

/// A numeric option's allowed values: those of the filter property it sets.
struct NumericOption
{
  const char* Name;
  double Min, Max;
  bool Integer;
};

const NumericOption NumericOptions[] = { { "--depth", 0, 8, true },
  { "--stroke-length", 0, 100, true }, { "--edge-offset", -1, 1, false },
  { "--edge-noise", 0, 1, false }, { "--edge-length", 0, 100, true },
  { "--sigma-fraction", 0, 1, false }, { "--field-smoothing", 0, 32, false },
  { "--contrast-top", 0, 4, false }, { "--contrast-bottom", 0, 4, false },
  { "--focus-weight", 0, 1, false }, { "--paper-strength", 0, 1, false },
  { "--seed", 0, INT_MAX, true }, { "--face-weight", 0, 100, false },
  { "--center-weight", 0, 100, false }, { "--full-detail-share", 0, 1, false },
  { "--omitted-share", 0, 1, false } };

const NumericOption* FindNumericOption(const std::string& name)
{
  for (const NumericOption& option : NumericOptions)
  {
    if (name == option.Name)
    {
      return &option;
    }
  }
  return nullptr;
}

std::string FormatNumber(double v)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", v);
  return text;
}

/// The value of a numeric option, or exit 2 saying what is allowed: a finite number in
/// the option's range (an integer for integer options; nothing wraps or is clamped).
double ParseNumber(const NumericOption& option, const char* text)
{
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  const std::string name = option.Name;
  if (!text[0] || *end)
  {
    Fail(2, "option " + name + " needs a number, not '" + text + "'");
  }
  if (!std::isfinite(v) || v < option.Min || v > option.Max ||
    (option.Integer && v != std::floor(v)))
  {
    Fail(2,
      "option " + name + " takes " + (option.Integer ? "an integer " : "a number ") + "from " +
        FormatNumber(option.Min) + " to " + FormatNumber(option.Max) + ", not '" + text + "'");
  }
  return v;
}

Options Parse(int argc, char* argv[])
{
  Options o;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    auto value = [&]() -> const char*
    {
      if (a + 1 >= argc)
      {
        Fail(2, "option " + arg + " needs a value");
      }
      return argv[++a];
    };
    if (arg == "-h" || arg == "--help")
    {
      std::fputs(Usage, stdout);
      std::exit(0);
    }
    else if (arg == "-o" || arg == "--output")
      o.Output = value();
    else if (arg == "--uniform")
      o.Uniform = true;
    else if (arg == "--exact")
      o.Exact = true;
    else if (arg == "--quiet")
      o.Quiet = true;
    else if (arg == "--overwrite")
      o.Overwrite = true;
    else if (arg == "--paper")
      o.Paper = value();
    else if (arg == "--save-stages")
      o.StagesDir = value();
    else if (arg == "--focus-mode")
    {
      o.FocusMode = value();
      if (o.FocusMode != "blend" && o.FocusMode != "replace")
        Fail(2, "--focus-mode is blend or replace, not '" + o.FocusMode + "'");
    }
    else if (arg == "--attention")
    {
      o.Attention = value();
      if (o.Attention != "cues" && o.Attention != "itti1998")
        Fail(2, "--attention is cues or itti1998, not '" + o.Attention + "'");
    }
    else if (arg == "--detail")
    {
      o.Detail = value();
      if (o.Detail != "plateau" && o.Detail != "linear")
        Fail(2, "--detail is plateau or linear, not '" + o.Detail + "'");
    }
    else if (arg == "--focus")
    {
      const std::string v = value();
      int used = 0;
      if (std::sscanf(v.c_str(), "%lf,%lf,%lf%n", &o.Focus[0], &o.Focus[1], &o.Focus[2], &used) !=
          3 ||
        used != static_cast<int>(v.size()) || !std::isfinite(o.Focus[0]) ||
        !std::isfinite(o.Focus[1]) || !std::isfinite(o.Focus[2]) || o.Focus[2] <= 0)
        Fail(2, "--focus needs X,Y,R in pixels with R > 0, not '" + v + "'");
      o.HasFocus = true;
    }
    else if (const NumericOption* numeric = FindNumericOption(arg))
      o.Numbers[arg] = ParseNumber(*numeric, value());
    else if (!arg.empty() && arg[0] == '-')
      Fail(2, "unknown option '" + arg + "'");
    else if (o.Input.empty())
      o.Input = arg;
    else
      Fail(2, "more than one input: '" + o.Input + "' and '" + arg + "'");
  }
  if (o.Input.empty())
    Fail(2, "no input image");
  if (o.Output.empty())
    Fail(2, "no output: give -o OUTPUT.png");
  return o;
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The photograph (or paper) at `path`, by the plugin's photograph reader: the one image
/// input layer of the tool, ParaView and Python (OpenCV's decoders, which report
/// truncated and corrupt files instead of crashing or drawing half an image).
vtkSmartPointer<vtkImageData> Read(const std::string& path)
{
  struct stat st;
  if (stat(path.c_str(), &st) != 0)
  {
    Fail(1, "cannot read '" + path + "': no such file");
  }
  vtkNew<vtkPhotographReader> reader;
  reader->SetFileName(path.c_str());
  std::string error;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&error);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* message)
    {
      if (message && static_cast<std::string*>(client)->empty())
      {
        *static_cast<std::string*>(client) = static_cast<const char*>(message);
      }
    });
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (!error.empty() || !image || image->GetNumberOfPoints() == 0)
  {
    // The reader's message names the file and says what is wrong with it.
    const std::string prefix = "Cannot read the photograph: ";
    const size_t at = error.find(prefix);
    std::string why = at == std::string::npos ? error : error.substr(at + prefix.size());
    while (!why.empty() && (why.back() == '\n' || why.back() == '.'))
    {
      why.pop_back();
    }
    Fail(1, why.empty() ? "cannot read '" + path + "'" : why);
  }
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(image);
  return copy;
}

std::string TemporaryBeside(const std::string& path);

/// Write `array` of `image` (1 component in [0, 1], or 3 x unsigned char) as a picture.
void Write(vtkImageData* image, const char* array, const std::string& path)
{
  vtkDataArray* values = image->GetPointData()->GetArray(array);
  vtkNew<vtkImageData> picture;
  picture->SetDimensions(image->GetDimensions());
  vtkNew<vtkUnsignedCharArray> bytes;
  const int nc = values->GetNumberOfComponents();
  bytes->SetNumberOfComponents(nc == 3 ? 3 : 1);
  bytes->SetNumberOfTuples(values->GetNumberOfTuples());
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < bytes->GetNumberOfComponents(); ++c)
    {
      const double v = values->GetComponent(i, c);
      const double b = values->GetDataType() == VTK_UNSIGNED_CHAR ? v : 255.0 * v;
      bytes->SetValue(i * bytes->GetNumberOfComponents() + c,
        static_cast<unsigned char>(std::min(255.0, std::max(0.0, b + 0.5))));
    }
  }
  picture->GetPointData()->SetScalars(bytes);
  const std::string lower = Lower(path);
  vtkSmartPointer<vtkImageWriter> writer;
  if (EndsWith(lower, ".jpg") || EndsWith(lower, ".jpeg"))
    writer = vtkSmartPointer<vtkJPEGWriter>::New();
  else if (EndsWith(lower, ".tif") || EndsWith(lower, ".tiff"))
    writer = vtkSmartPointer<vtkTIFFWriter>::New();
  else
    writer = vtkSmartPointer<vtkPNGWriter>::New();
  // Into a temporary file beside the target, renamed over it only once complete: a
  // failed or interrupted write (a full disk) leaves whatever was there untouched.
  const std::string temporary = TemporaryBeside(path);
  writer->SetInputData(picture);
  writer->SetFileName(temporary.c_str());
  vtkNew<vtkCallbackCommand> quiet; // VTK's "Ran out of disk space" for any failure
  writer->AddObserver(vtkCommand::ErrorEvent, quiet);
  errno = 0;
  writer->Write();
  const int written = errno;
  if (writer->GetErrorCode() != 0 || std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    const int why = errno ? errno : written;
    std::remove(temporary.c_str()); // ours, never a file the user had
    Fail(1, "cannot write '" + path + "'" + (why ? std::string(": ") + std::strerror(why) : ""));
  }
}

/// The folder of `path` ("." if none).
std::string FolderOf(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

/// A file name beside `path` that nothing uses: where a write goes before it is renamed.
std::string TemporaryBeside(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string stem = FolderOf(path) + "/." + name + ".partial-" + std::to_string(getpid());
  std::string candidate = stem;
  for (int n = 2; access(candidate.c_str(), F_OK) == 0; ++n)
  {
    candidate = stem + "-" + std::to_string(n); // never one that exists
  }
  return candidate;
}

/// True if `a` and `b` are the same existing file (a link or another spelling too).
bool SameFile(const std::string& a, const std::string& b)
{
  struct stat sa, sb;
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
    sa.st_ino == sb.st_ino;
}

/// Make `folder` and its parents, as mkdir -p; false if that fails or it is not writable.
bool MakeFolders(const std::string& folder)
{
  for (size_t at = 1; at <= folder.size(); ++at)
  {
    if (at == folder.size() || folder[at] == '/')
    {
      const std::string part = folder.substr(0, at);
      if (mkdir(part.c_str(), 0755) != 0 && errno != EEXIST)
      {
        return false;
      }
    }
  }
  return access(folder.c_str(), W_OK) == 0;
}

/// Before any work: the output can be written and would destroy nothing the user had.
void CheckOutputs(const Options& o)
{
  for (const std::string* source : { &o.Input, &o.Paper })
  {
    if (!source->empty() && SameFile(o.Output, *source) && !o.Overwrite)
    {
      Fail(2,
        "the output '" + o.Output + "' is the " + (source == &o.Input ? "input" : "paper") +
          " file: give another output, or --overwrite to replace it");
    }
  }
  struct stat existing;
  if (stat(o.Output.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode))
  {
    Fail(1, "cannot write '" + o.Output + "': it exists and is not a regular file");
  }
  if (access(FolderOf(o.Output).c_str(), W_OK) != 0)
  {
    Fail(1,
      "cannot write '" + o.Output + "': its folder '" + FolderOf(o.Output) + "' " +
        (access(FolderOf(o.Output).c_str(), F_OK) != 0 ? "does not exist" : "is not writable"));
  }
  if (!o.StagesDir.empty() && !MakeFolders(o.StagesDir))
  {
    Fail(1, "cannot write the stages into '" + o.StagesDir + "': " + std::strerror(errno));
  }
}

} // namespace

int main(int argc, char* argv[])
{
  // A drawing allocates and frees many image-sized buffers; glibc hands blocks this big
  // back to the kernel at once, so each new one page-faults and is zeroed again (a fifth
  // of the time of a 16-megapixel drawing). This tool runs one job and exits: keep them.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
  const Options o = Parse(argc, argv);
  CheckOutputs(o);
  auto photo = Read(o.Input);
  int dims[3];
  photo->GetDimensions(dims);
  if (dims[2] > 1)
  {
    Fail(1, "'" + o.Input + "' is a 3D volume, not a photograph");
  }
  if (dims[0] < 16 || dims[1] < 16)
  {
    Fail(1,
      "'" + o.Input + "' is " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
        " pixels: too small to draw (16 x 16 at least)");
  }

  vtkNew<vtkAccentedPencilDrawing> drawing;
  drawing->SetInputData(photo);
  auto number = [&](const char* name, double fallback)
  {
    auto it = o.Numbers.find(name);
    return it == o.Numbers.end() ? fallback : it->second;
  };
  drawing->SetUniform(o.Uniform);
  drawing->SetAttentionModel(o.Attention == "itti1998" ? 0 : 1);
  drawing->SetDetailMapping(o.Detail == "linear" ? 0 : 1);
  drawing->SetFullDetailShare(number("--full-detail-share", drawing->GetFullDetailShare()));
  drawing->SetOmittedShare(number("--omitted-share", drawing->GetOmittedShare()));
  drawing->SetFaceWeight(number("--face-weight", drawing->GetFaceWeight()));
  drawing->SetCenterPriorWeight(number("--center-weight", drawing->GetCenterPriorWeight()));
  drawing->SetDepth(static_cast<int>(number("--depth", 3)));
  drawing->SetStrokeLength(static_cast<int>(number("--stroke-length", 10)));
  drawing->SetEdgeOffset(number("--edge-offset", 0.03));
  drawing->SetEdgeNoiseThreshold(number("--edge-noise", 0.3));
  drawing->SetEdgeLength(static_cast<int>(number("--edge-length", 6)));
  drawing->SetSigmaFraction(number("--sigma-fraction", 1.0 / 12.0));
  drawing->SetFieldSmoothing(number("--field-smoothing", 3));
  drawing->SetContrastTop(number("--contrast-top", 1.5));
  drawing->SetContrastBottom(number("--contrast-bottom", 0.5));
  drawing->SetPaperStrength(number("--paper-strength", 0.15));
  drawing->SetSeed(static_cast<int>(number("--seed", 1)));
  drawing->SetLICAlgorithm(
    o.Exact ? vtkLineIntegralConvolution::PER_PIXEL : vtkLineIntegralConvolution::STREAMLINE_REUSE);
  if (o.HasFocus)
  {
    if (o.Focus[0] < 0 || o.Focus[1] < 0 || o.Focus[0] > dims[0] - 1 || o.Focus[1] > dims[1] - 1)
    {
      std::fprintf(stderr,
        "accent-pencil: warning: --focus %g,%g lies outside the %d x %d image; the spot "
        "reaches in only as far as its radius\n",
        o.Focus[0], o.Focus[1], dims[0], dims[1]);
    }
    // Pixels from the top left, as image viewers show them; VTK's rows start at the bottom.
    const double* origin = photo->GetOrigin();
    const double* spacing = photo->GetSpacing();
    drawing->SetFocusPoint(origin[0] + spacing[0] * o.Focus[0],
      origin[1] + spacing[1] * (dims[1] - 1 - o.Focus[1]), origin[2]);
    drawing->SetFocusRadius(o.Focus[2] * spacing[0]);
    drawing->SetFocusMode(o.FocusMode == "replace" ? 2 : 1);
    drawing->SetFocusWeight(number("--focus-weight", 0.5));
  }
  vtkSmartPointer<vtkImageData> paper;
  if (!o.Paper.empty())
  {
    paper = Read(o.Paper);
    drawing->SetInputData(1, paper);
  }

  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void*)
    {
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      const double f = algorithm->GetProgress();
      const char* stage = algorithm->GetProgressText();
      const int width = 40, done = static_cast<int>(f * width + 0.5);
      // The stage's name, padded so a shorter one overwrites a longer one.
      std::fprintf(stderr, "\r[%s%s] %3d%% %-40s", std::string(done, '#').c_str(),
        std::string(width - done, ' ').c_str(), static_cast<int>(f * 100 + 0.5),
        stage ? stage : "");
      std::fflush(stderr);
    });
  if (!o.Quiet)
  {
    drawing->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  drawing->Update();
  if (!o.Quiet)
  {
    std::fprintf(stderr, "\n");
  }
  vtkImageData* out = drawing->GetOutput();
  if (!out->GetPointData()->GetArray("PencilRGB"))
  {
    Fail(1, "the drawing failed (see the messages above)");
  }
  Write(out, "PencilRGB", o.Output);

  if (!o.StagesDir.empty())
  {
    // The orientation field, drawn as a LIC of noise so a person can see it.
    vtkNew<vtkLineIntegralConvolution> fieldPicture;
    fieldPicture->SetInputData(out);
    fieldPicture->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Orientation");
    fieldPicture->SetVectorMode(vtkLineIntegralConvolution::ORIENTATION);
    fieldPicture->SetKernelHalfLength(12);
    fieldPicture->SetContrastEnhancement(vtkLineIntegralConvolution::HISTOGRAM_EQUALIZATION);
    fieldPicture->SetOutputArrayName("OrientationLIC");
    fieldPicture->Update();
    const std::pair<const char*, const char*> stages[] = { { "Saliency", "saliency" },
      { "DrawMap", "drawmap" }, { "MultiResolution", "multiresolution" }, { "Edges", "edges" },
      { "Strokes", "strokes" }, { "Pencil", "pencil" } };
    for (const auto& stage : stages)
    {
      Write(out, stage.first, o.StagesDir + "/" + stage.second + ".png");
    }
    const std::pair<const char*, const char*> cues[] = { { "IttiSaliency", "ittisaliency" },
      { "FaceAttention", "faces" }, { "CenterPrior", "centerprior" } };
    for (const auto& cue : cues)
    {
      if (out->GetPointData()->GetArray(cue.first))
      {
        Write(out, cue.first, o.StagesDir + "/" + cue.second + ".png");
      }
    }
    Write(fieldPicture->GetOutput(), "OrientationLIC", o.StagesDir + "/orientation.png");
  }
  return 0;
}
