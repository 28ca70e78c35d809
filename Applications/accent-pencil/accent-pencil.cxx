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

#include <CLI/CLI.hpp>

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
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace
{

const char* Description =
  R"(Turns a photograph into an accentuated pencil drawing (Hata, Toyoura & Mao 2012): the
focus of attention (an Itti-Koch-Niebur saliency map, with faces and a centre prior by
default) is drawn with fine, dense strokes and crisp edges, the periphery with rough,
sparse ones.

INPUT is a photograph OpenCV decodes (PNG, JPEG, TIFF, BMP, WebP, PNM, ...); OUTPUT is
.png (default), .jpg/.jpeg or .tif/.tiff.)";

const char* Footer =
  R"(A drawing takes about 120 bytes a pixel: a photograph that would not fit in the memory
available is refused before it is decoded (see --max-size and --max-pixels).
Exit status: 0 drawn, 1 the input, the output or the drawing failed, 2 bad options.)";

// A drawing's peak memory, measured with /usr/bin/time -v: 190 MB at 0.75 megapixels,
// 434 MB at 3, 1.46 GB at 12 (113 bytes a pixel above 100 MB), with a margin.
constexpr double DrawingBytesPerPixel = 120.0;
constexpr double DrawingBaseBytes = 100e6;

double DrawingPeakBytes(double pixels)
{
  return DrawingBaseBytes + DrawingBytesPerPixel * pixels;
}

/// The memory this process may still take: what the kernel calls available, within the
/// cgroup's limit (containers, CI) and the address-space limit (ulimit -v).
double AvailableMemoryBytes()
{
  double available = 0.0;
  if (FILE* meminfo = std::fopen("/proc/meminfo", "r"))
  {
    char line[256];
    while (std::fgets(line, sizeof(line), meminfo))
    {
      double kb = 0.0;
      if (std::sscanf(line, "MemAvailable: %lf kB", &kb) == 1)
        available = kb * 1024.0;
    }
    std::fclose(meminfo);
  }
  auto readNumber = [](const char* path)
  {
    double v = 0.0;
    if (FILE* f = std::fopen(path, "r"))
    {
      if (std::fscanf(f, "%lf", &v) != 1) // "max" for no limit
        v = 0.0;
      std::fclose(f);
    }
    return v;
  };
  const double cgroupMax = readNumber("/sys/fs/cgroup/memory.max");
  if (cgroupMax > 0.0)
  {
    const double room = cgroupMax - readNumber("/sys/fs/cgroup/memory.current");
    available = available > 0.0 ? std::min(available, room) : room;
  }
  struct rlimit limit;
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
  {
    const double room = static_cast<double>(limit.rlim_cur);
    available = available > 0.0 ? std::min(available, room) : room;
  }
  return available > 0.0 ? available : 4e9; // unknown: assume a small machine
}

struct Options
{
  std::string Input, Output, Paper, StagesDir;
  bool Uniform = false, Exact = false, Quiet = false, Overwrite = false, Color = false;
  std::string PencilBox = "24"; // 12, 24, photo or a pencil box file
  std::string Attention = "cues", Detail = "plateau", FocusMode = "blend", FocusText;
  bool HasFocus = false;
  double Focus[3] = { 0, 0, 0 };
  double MaxPixels = 0.0; // 0: what the memory available allows
  double MaxSide = 0.0;   // 0: full size
  // The drawing's numbers, each defaulting to the filter's own default.
  double Depth, StrokeLength, EdgeOffset, EdgeNoise, EdgeLength, SigmaFraction, FieldSmoothing,
    ContrastTop, ContrastBottom, FocusWeight, PaperStrength, Seed, FaceWeight, CenterWeight,
    FullDetailShare, OmittedShare, PhotoPencils, PencilsPerPixel, PeripherySaturation;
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

std::string FormatNumber(double v)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", v);
  return text;
}

/// A finite number from `min` to `max` (an integer if `integer`): nothing wraps, is
/// clamped or becomes NaN; the message says what is allowed.
CLI::Validator NumberIn(double min, double max, bool integer)
{
  return CLI::Validator(
    [=](std::string& text) -> std::string
    {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end)
      {
        return "needs a number, not '" + text + "'";
      }
      if (!std::isfinite(v) || v < min || v > max || (integer && v != std::floor(v)))
      {
        return std::string("takes ") + (integer ? "an integer " : "a number ") + "from " +
          FormatNumber(min) + " to " + FormatNumber(max) + ", not '" + text + "'";
      }
      return "";
    },
    "[" + FormatNumber(min) + ", " + FormatNumber(max) + "]");
}

/// X,Y,R: exactly three finite numbers, R > 0.
CLI::Validator FocusSpot()
{
  return CLI::Validator(
    [](std::string& text) -> std::string
    {
      double x, y, r;
      int used = 0;
      if (std::sscanf(text.c_str(), "%lf,%lf,%lf%n", &x, &y, &r, &used) != 3 ||
        used != static_cast<int>(text.size()) || !std::isfinite(x) || !std::isfinite(y) ||
        !std::isfinite(r) || r <= 0)
      {
        return "needs X,Y,R in pixels with R > 0, not '" + text + "'";
      }
      return "";
    },
    "");
}

/// A numeric option: the Options field it fills and the drawing's property it sets.
struct NumberOption
{
  const char* Name;
  double* Value;
  bool Integer;
  const char* Help;
  std::function<void(vtkAccentedPencilDrawing*, double)> Set;
  std::function<double(vtkAccentedPencilDrawing*)> Get;
};

#define ACCENTPENCIL_NUMBER(name, field, Property, integer, help)                                  \
  NumberOption                                                                                     \
  {                                                                                                \
    name, &o.field, integer, help,                                                                 \
      [](vtkAccentedPencilDrawing* d, double v)                                                    \
    { d->Set##Property(static_cast<decltype(d->Get##Property())>(v)); },                           \
      [](vtkAccentedPencilDrawing* d) { return static_cast<double>(d->Get##Property()); }          \
  }

std::vector<NumberOption> NumberOptions(Options& o)
{
  return { ACCENTPENCIL_NUMBER("--face-weight", FaceWeight, FaceWeight, false,
             "cues: weight of the faces found, 0 = none"),
    ACCENTPENCIL_NUMBER("--center-weight", CenterWeight, CenterPriorWeight, false,
      "cues: weight of the centre prior"),
    ACCENTPENCIL_NUMBER("--full-detail-share", FullDetailShare, FullDetailShare, false,
      "plateau: share of the picture in full detail"),
    ACCENTPENCIL_NUMBER(
      "--omitted-share", OmittedShare, OmittedShare, false, "plateau: share left as paper"),
    ACCENTPENCIL_NUMBER("--depth", Depth, Depth, true, "pyramid depth"),
    ACCENTPENCIL_NUMBER(
      "--stroke-length", StrokeLength, StrokeLength, true, "stroke LIC half length, layer pixels"),
    ACCENTPENCIL_NUMBER("--edge-offset", EdgeOffset, EdgeOffset, false,
      "adaptive-threshold offset: more, fewer edges"),
    ACCENTPENCIL_NUMBER(
      "--edge-noise", EdgeNoise, EdgeNoiseThreshold, false, "edge noise threshold"),
    ACCENTPENCIL_NUMBER("--edge-length", EdgeLength, EdgeLength, true, "edge LIC half length"),
    ACCENTPENCIL_NUMBER("--sigma-fraction", SigmaFraction, SigmaFraction, false,
      "Draw Map blur, fraction of the larger side"),
    ACCENTPENCIL_NUMBER(
      "--field-smoothing", FieldSmoothing, FieldSmoothing, false, "orientation smoothing, pixels"),
    ACCENTPENCIL_NUMBER(
      "--contrast-top", ContrastTop, ContrastTop, false, "contrast at full resolution"),
    ACCENTPENCIL_NUMBER(
      "--contrast-bottom", ContrastBottom, ContrastBottom, false, "contrast at the lowest layer"),
    ACCENTPENCIL_NUMBER(
      "--focus-weight", FocusWeight, FocusWeight, false, "blend weight of --focus"),
    ACCENTPENCIL_NUMBER(
      "--paper-strength", PaperStrength, PaperStrength, false, "paper grain strength"),
    ACCENTPENCIL_NUMBER("--seed", Seed, Seed, true, "seed of the dithering and the paper"),
    ACCENTPENCIL_NUMBER("--photo-pencils", PhotoPencils, PhotoPencilCount, true,
      "--pencil-box photo: how many pencils"),
    ACCENTPENCIL_NUMBER("--pencils-per-pixel", PencilsPerPixel, PencilsPerPixel, true,
      "--color: the most pencils one pixel mixes"),
    ACCENTPENCIL_NUMBER("--periphery-saturation", PeripherySaturation, PeripherySaturation, false,
      "--color: saturation kept where attention is least") };
}
#undef ACCENTPENCIL_NUMBER

Options Parse(int argc, char* argv[])
{
  Options o;
  CLI::App app(Description, "accent-pencil");
  app.footer(Footer);
  app.get_formatter()->column_width(30);
  app.add_option("INPUT", o.Input, "the photograph")->type_name("FILE")->required();
  app.add_option("-o,--output", o.Output, "where to write the drawing")
    ->type_name("FILE")
    ->required();
  app.add_flag("--uniform", o.Uniform, "the unaccentuated drawing of Mao et al. 2001");
  CLI::Option* color = app.add_flag(
    "--color,--colour", o.Color, "draw with colour pencils (the PNG is RGB) instead of\ngraphite");
  app
    .add_option("--pencil-box", o.PencilBox,
      "--color: the pencils: 12 or 24 (built in), photo (the\n"
      "photo's own colours) or a palette file (GIMP .gpl,\n"
      "or lines of \"#RRGGBB name\")")
    ->type_name("BOX")
    ->default_str("24")
    ->needs(color)
    ->check(CLI::IsMember({ "12", "24", "photo" }) | CLI::ExistingFile);
  app
    .add_option("--attention", o.Attention,
      "where the viewer looks: cues (the Itti map, faces, a\n"
      "centre prior) or itti1998 (the paper's model exactly)")
    ->type_name("MODEL")
    ->check(CLI::IsMember({ "cues", "itti1998" }))
    ->capture_default_str();
  app
    .add_option("--detail", o.Detail,
      "how attention becomes detail: plateau (the most-attended\n"
      "share in full detail, the least-attended left as paper,\n"
      "a smooth band between) or linear (the paper's)")
    ->type_name("MAPPING")
    ->check(CLI::IsMember({ "plateau", "linear" }))
    ->capture_default_str();
  // Each number's default and range are the filter's own: read from a fresh drawing, and
  // from what its setter clamps to.
  vtkNew<vtkAccentedPencilDrawing> probe;
  for (const NumberOption& n : NumberOptions(o))
  {
    *n.Value = n.Get(probe);
    const double big = n.Integer ? INT_MAX : 1e300;
    n.Set(probe, -big);
    const double min = n.Get(probe);
    n.Set(probe, big);
    const double max = n.Get(probe);
    app.add_option(n.Name, *n.Value, n.Help)
      ->type_name(n.Integer ? "INT" : "NUM")
      ->check(NumberIn(min, max, n.Integer))
      ->default_str(FormatNumber(*n.Value));
  }
  for (const char* name : { "--photo-pencils", "--pencils-per-pixel", "--periphery-saturation" })
  {
    app.get_option(name)->needs(color); // silently ignored in grey otherwise
  }
  app
    .add_option("--focus", o.FocusText, "a focus spot at pixel (X, Y) from the top left, radius R")
    ->type_name("X,Y,R")
    ->check(FocusSpot().description(""));
  app.add_option("--focus-mode", o.FocusMode, "how --focus joins the attention: blend or replace")
    ->type_name("MODE")
    ->check(CLI::IsMember({ "blend", "replace" }))
    ->capture_default_str();
  app
    .add_option(
      "--paper", o.Paper, "a paper texture image (tiled) instead of the procedural\ngrain")
    ->type_name("FILE");
  app.add_flag(
    "--exact", o.Exact, "per-pixel LIC (about twice as slow; streamline reuse by\ndefault)");
  app
    .add_option("--max-size", o.MaxSide,
      "reduce the photograph on reading to at most this many\npixels a side")
    ->type_name("INT")
    ->check(NumberIn(16, INT_MAX, true));
  app
    .add_option("--max-pixels", o.MaxPixels,
      "the largest photograph drawn, in pixels [what the memory\n"
      "available allows]")
    ->type_name("NUM")
    ->check(NumberIn(256, 1e12, false));
  app
    .add_option(
      "--save-stages", o.StagesDir, "also write every intermediate as PNG into this folder")
    ->type_name("DIR");
  app.add_flag(
    "--overwrite", o.Overwrite, "allow the output to replace the input or the paper file");
  app.add_flag("--quiet", o.Quiet, "no progress bar");
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp& help)
  {
    std::exit(app.exit(help));
  }
  catch (const CLI::ParseError& e)
  {
    Fail(2, e.what());
  }
  if (!o.FocusText.empty())
  {
    std::sscanf(o.FocusText.c_str(), "%lf,%lf,%lf", &o.Focus[0], &o.Focus[1], &o.Focus[2]);
    o.HasFocus = true;
  }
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

/// What an algorithm said while it ran: its first error (its executive's too) and its
/// warnings, without VTK's log prefix and colour codes, to be said as the tool's own.
struct Messages
{
  std::string Error;
  std::vector<std::string> Warnings;
  /// Print the warnings ("accent-pencil: warning: ...") and forget them.
  void PrintWarnings()
  {
    for (const std::string& warning : this->Warnings)
    {
      std::fprintf(stderr, "accent-pencil: warning: %s\n", warning.c_str());
    }
    this->Warnings.clear();
  }
};

/// Record `algorithm`'s messages in `messages` instead of VTK's log; the observer is
/// returned, to live as long as the algorithm runs.
vtkSmartPointer<vtkCallbackCommand> RecordMessages(vtkAlgorithm* algorithm, Messages& messages)
{
  auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
  observer->SetClientData(&messages);
  observer->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void* message)
    {
      if (!message)
      {
        return;
      }
      auto* said = static_cast<Messages*>(client);
      std::string text = static_cast<const char*>(message);
      if (event == vtkCommand::WarningEvent)
      {
        const size_t at = text.find("): "); // "vtkClass (0x...): what" -> "what"
        text = at == std::string::npos ? text : text.substr(at + 3);
        while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        {
          text.pop_back();
        }
        said->Warnings.push_back(text);
      }
      else if (said->Error.empty())
      {
        said->Error = text;
      }
    });
  algorithm->AddObserver(vtkCommand::ErrorEvent, observer);
  algorithm->AddObserver(vtkCommand::WarningEvent, observer);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  return observer;
}

/**
 * The photograph (or paper) at `path`, by the plugin's photograph reader: the one image
 * input layer of the tool, ParaView and Python (OpenCV's decoders, which report
 * truncated and corrupt files instead of crashing or drawing half an image). The memory
 * budget is checked on the file's header, before anything of its size is allocated.
 */
vtkSmartPointer<vtkImageData> Read(const std::string& path, const Options& o)
{
  struct stat st;
  if (stat(path.c_str(), &st) != 0)
  {
    Fail(1, "cannot read '" + path + "': no such file");
  }
  const double available = AvailableMemoryBytes();
  // Given --max-pixels, the user decides; otherwise what the memory available draws.
  const double maxPixels = o.MaxPixels > 0.0
    ? o.MaxPixels
    : std::max(1e6, (available - DrawingBaseBytes) / DrawingBytesPerPixel);
  vtkNew<vtkPhotographReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetMaximumPixels(maxPixels);
  reader->SetMaximumDecodedBytes(o.MaxPixels > 0.0 ? 0.0 : available);
  reader->SetMaximumSide(static_cast<int>(o.MaxSide));
  Messages said;
  auto observer = RecordMessages(reader, said);
  reader->Update();
  said.PrintWarnings();
  const std::string& error = said.Error;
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
    if (reader->GetRefusedAsTooLarge())
    {
      // What it would take, and the ways out.
      const int* size = reader->GetSizeInFile();
      const double pixels = static_cast<double>(size[0]) * size[1];
      const double side = std::max(size[0], size[1]);
      const int fits = static_cast<int>(side * std::sqrt(std::min(1.0, maxPixels / pixels)) * 0.98);
      char more[400];
      if (o.MaxPixels > 0.0)
        std::snprintf(more, sizeof(more),
          ": give --max-size %d to reduce it on reading, or a larger --max-pixels",
          std::max(16, fits));
      else
        std::snprintf(more, sizeof(more),
          ".\nDrawing it takes about %.1f GB and %.1f GB are available: give --max-size %d to "
          "reduce it on reading, or --max-pixels %.0f to draw it anyway",
          DrawingPeakBytes(pixels) / 1e9, available / 1e9, std::max(16, fits), pixels);
      why += size[0] > 0 ? more : "";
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
  Options o = Parse(argc, argv);
  CheckOutputs(o);
  auto photo = Read(o.Input, o);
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
  drawing->SetUniform(o.Uniform);
  drawing->SetAttentionModel(o.Attention == "itti1998" ? 0 : 1);
  drawing->SetDetailMapping(o.Detail == "linear" ? 0 : 1);
  for (const NumberOption& n : NumberOptions(o))
  {
    n.Set(drawing, *n.Value);
  }
  if (o.Color)
  {
    drawing->SetColorModeToColorPencils();
    if (o.PencilBox == "12" || o.PencilBox == "24")
    {
      drawing->SetPencilBox(
        o.PencilBox == "12" ? vtkAccentedPencilDrawing::BOX_12 : vtkAccentedPencilDrawing::BOX_24);
    }
    else if (o.PencilBox == "photo")
    {
      drawing->SetPencilBoxToFromPhoto();
    }
    else
    {
      drawing->SetPencilBoxToFromFile();
      drawing->SetPencilBoxFileName(o.PencilBox.c_str());
    }
  }
  // The stages' arrays only when they are written: a lower peak for large photographs.
  drawing->SetKeepIntermediates(!o.StagesDir.empty());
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
  }
  vtkSmartPointer<vtkImageData> paper;
  if (!o.Paper.empty())
  {
    paper = Read(o.Paper, o);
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
  // The heap keeps what is freed (main), but the last steps, where the drawing peaks, ask
  // for blocks that the holes left by the steps before do not fit: those holes' pages go
  // back as the edges, the strokes and the composite begin, so that they are not counted
  // on top of those steps' own (16 Mpixel: in colour 1.28 -> 1.15 GB, in grey 0.96 ->
  // 0.89 GB, for about 0.6 s of page faults' system time).
  std::string trimmedAt;
  vtkNew<vtkCallbackCommand> trimBeforeLastSteps;
  trimBeforeLastSteps->SetClientData(&trimmedAt);
  trimBeforeLastSteps->SetCallback(
    [](vtkObject* caller, unsigned long, void* clientData, void*)
    {
      std::string& last = *static_cast<std::string*>(clientData);
      const char* stage = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
      for (const char* step : { "edges", "strokes", "composite" })
      {
        if (stage && std::strstr(stage, step) && last != step)
        {
          malloc_trim(0);
          last = step;
        }
      }
    });
  drawing->AddObserver(vtkCommand::ProgressEvent, trimBeforeLastSteps);
  Messages said;
  auto observer = RecordMessages(drawing, said);
  drawing->Update();
  if (!o.Quiet)
  {
    std::fprintf(stderr, "\n");
  }
  said.PrintWarnings();
  const std::string& error = said.Error;
  vtkImageData* out = drawing->GetOutput();
  const char* result = o.Color ? "PencilColor" : "PencilRGB";
  if (!error.empty() || !out->GetPointData()->GetArray(result))
  {
    // The filter's own message says what went wrong ("Cannot draw: ...").
    const size_t at = error.find("Cannot draw: ");
    std::string why = at == std::string::npos ? error : error.substr(at + 13);
    while (!why.empty() && (why.back() == '\n' || why.back() == '.'))
    {
      why.pop_back();
    }
    Fail(1, why.empty() ? "the drawing failed" : "cannot draw: " + why);
  }
  Write(out, result, o.Output);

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
      { "Strokes", "strokes" }, { "LayerStrokes1", "strokes-layer1" },
      { "LayerStrokes2", "strokes-layer2" }, { "LayerStrokes3", "strokes-layer3" },
      { "Pencil", "pencil" } };
    for (const auto& stage : stages)
    {
      if (out->GetPointData()->GetArray(stage.first)) // the colour drawing has layers
      {
        Write(out, stage.first, o.StagesDir + "/" + stage.second + ".png");
      }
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
