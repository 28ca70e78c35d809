// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LineIntegralConvolution.h
 * @brief CPU line integral convolution (LIC) of a 2D texture along a 2D vector field.
 *
 * The one LIC kernel of AccentPencil: vtkLineIntegralConvolution, the pencil edge
 * enhancement and the pencil stroke pyramid all call ComputeLineIntegralConvolution.
 * Nothing here knows VTK; buffers are plain row-major float arrays.
 *
 * Conventions
 * - A window is a W x H block of a larger (global) image; pixel (i, j) of the window is
 *   global pixel (OriginX + i, OriginY + j). Positions are in window index units, pixel
 *   centres at integer coordinates.
 * - Vectors are interleaved (vx, vy) in index units (already divided by the spacing).
 *   Non-finite vectors are treated as zero; a zero vector stops a streamline. With
 *   NormalizeVectors each pixel's vector is made a unit vector before interpolation,
 *   so bilinear lookups weigh directions, not magnitudes, and the magnitude does not
 *   matter at all (1e-15 and 1e25 work like 1).
 * - Texture samples are bilinear; one that is not finite (a corner of its cell with a
 *   weight above 0 is NaN or infinite) is skipped (carries no weight), and a pixel whose
 *   samples are all skipped gets 0. A corner of weight 0 takes no part, so a sample at
 *   a pixel centre is that pixel's value. No NaN ever reaches the output.
 * - A streamline stops at the window edge (Boundary::Stop) or wraps around it
 *   (Boundary::Periodic, where the window must be the whole domain).
 * - The convolution is normalised by the weights of the samples actually taken, so a
 *   streamline that stops early is not darkened.
 */
#ifndef accentpencil_core_LineIntegralConvolution_h
#define accentpencil_core_LineIntegralConvolution_h

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace accentpencil
{
namespace core
{

enum class LICKernelShape
{
  Box = 0,      ///< all samples weigh the same (the classic LIC; FastLIC applies)
  Triangle = 1, ///< weight falls linearly to zero past the last sample
  Hann = 2,     ///< raised cosine
  Gaussian = 3  ///< sigma = half length / 2.5
};

enum class LICIntegrator
{
  Euler = 0,       ///< one vector lookup per step
  RungeKutta2 = 1, ///< midpoint rule, two bilinear vector lookups per step
  RungeKutta4 = 2  ///< classic RK4, four lookups per step
};

enum class LICVectorMode
{
  Velocity = 0,   ///< the vector's sign matters: forward along v, backward along -v
  Orientation = 1 ///< sign-free line field: each lookup is flipped to agree with the last step
};

enum class LICBoundary
{
  Stop = 0,    ///< streamlines end at the edge of the domain
  Periodic = 1 ///< streamlines wrap around; the window must be the whole domain
};

/// The batch tracer that steps the streamlines. All give the same bits (each float
/// operation the same, in the same order); they differ only in speed.
enum class LICTracer
{
  Fastest = 0,  ///< the fastest this CPU and build have, by a calibration (LICFastestTracer)
  Portable = 1, ///< plain C++, lanes stepped in turn; any CPU, any boundary
  AVX2 = 2,     ///< 4 x 8 lanes with AVX2, stepped phase by phase
  AVX512 = 3,   ///< 2 x 16 lanes with AVX-512F/DQ and masks, phase by phase
  SSE41 = 4     ///< 8 x 4 lanes with SSE4.1, phase by phase: x86-64 CPUs without AVX2
};

enum class LICAlgorithm
{
  /// Every pixel integrates its own streamline through its centre: exact, and
  /// any piece of an image equals the same region of the whole, bit for bit.
  PerPixel = 0,
  /// FastLIC (Stalling & Hege 1995): long streamlines are traced once and a running
  /// sum of the box kernel is handed to every pixel they cross. Cost nearly
  /// independent of the kernel length; box kernel only (other shapes fall back to
  /// PerPixel). Work is split in tiles aligned to the global pixel grid, so the result
  /// does not depend on thread count or piece split either, but differs from PerPixel
  /// by the streamline-reuse approximation (tested bound: see the tests).
  StreamlineReuse = 1
};

struct LICParameters
{
  int KernelHalfLength = 10; ///< samples taken each way from the centre (>= 0)
  double StepSize = 1.0;     ///< step between samples, in pixels (> 0)
  LICKernelShape KernelShape = LICKernelShape::Box;
  LICIntegrator Integrator = LICIntegrator::RungeKutta2;
  LICVectorMode VectorMode = LICVectorMode::Velocity;
  LICBoundary Boundary = LICBoundary::Stop;
  LICAlgorithm Algorithm = LICAlgorithm::PerPixel;
  /// On: every step has length StepSize (streamline arc length). Off: a step is
  /// StepSize * v, with |v| in pixels per unit capped at 1, so slow flow gives short
  /// streaks while the reach of the kernel (and the padding for streaming) stays bounded.
  bool NormalizeVectors = true;
  int Iterations = 1; ///< LIC applied again to its own result (>= 1)
  /// StreamlineReuse only: extra samples traced past the kernel at each end, i.e. how
  /// many neighbouring pixels one streamline can serve.
  int StreamlineExtension = 96;
  /// Which tracer steps the streamlines (see LICTracer); one the CPU or build lacks is
  /// replaced by the fastest it has. The choice exists so tests can compare them.
  LICTracer Tracer = LICTracer::Fastest;
};

/// Most textures one LIC convolves along the same streamlines at once (LICInput).
constexpr int LICMaxTextures = 4;

/// Side length, in pixels, of the global tiles StreamlineReuse works in.
constexpr int LICReuseTileSize = 64;

/**
 * How far (in pixels, along each axis) the output of one pixel can depend on input
 * data: the padding a caller must add to a requested region so that the region is
 * computed exactly as in the whole image. For StreamlineReuse the region must also be
 * rounded out to the tile grid first (see LICAlignRegionToTiles).
 */
int LICInputReach(const LICParameters& parameters);

/// Round [x0, x1) x [y0, y1) (global indices) out to the StreamlineReuse tile grid.
void LICAlignRegionToTiles(int& x0, int& x1, int& y0, int& y1);

/// The kernel weights w[0..L] (w[0] for the centre, symmetric), unnormalised.
std::vector<float> LICKernelWeights(LICKernelShape shape, int halfLength);

struct LICWindow
{
  int Width = 0;
  int Height = 0;
  int OriginX = 0; ///< global index of window pixel (0, 0)
  int OriginY = 0;
};

/// Told a StreamlineReuse tile's rectangle [x0, x1) x [y0, y1) (window coordinates,
/// clipped to the window), false if none of its pixels is needed. Called from several
/// threads at once.
using LICTileFilter = std::function<bool(int x0, int x1, int y0, int y1)>;

/// A rectangle [X0, X1) x [Y0, Y1) in window coordinates.
struct LICRegion
{
  int X0 = 0, X1 = 0, Y0 = 0, Y1 = 0;
  /// Optional, for a caller that needs only part of the rectangle (the pencil layers,
  /// used only where the Draw Map gives them weight). StreamlineReuse skips the tiles it
  /// refuses, whose pixels keep the output's values; every other tile is computed as
  /// without it (tiles are independent). The per-pixel LIC computes the whole rectangle.
  LICTileFilter Needed;
};

/// Called with the fraction done (0..1) from the calling thread between blocks of
/// rows; returning false aborts (the output is then incomplete).
using LICProgress = std::function<bool(double)>;

/**
 * The input of a LIC in the layout its tracers read, for a caller that can write it in
 * place: one copy of the vectors and of the texture less than passing plain arrays
 * (for the VTK filter at 4096 x 4096, 190 MB less at the peak). Write row j (j in
 * [0, Height)) of the window's vectors to VectorRow(j) (2 * Width floats: vx, vy
 * interleaved, index units) and of its texture to TextureRow(j) (Width floats), then
 * hand the input to ComputeLineIntegralConvolution, which finishes it in place (the
 * padding, and the vectors prepared as the conventions above say): it is spent afterwards.
 *
 * With `textures` > 1 (at most LICMaxTextures) the LIC convolves several textures along
 * the same streamlines, traced once: write texture k's rows to TextureRow(j, k).
 */
class LICInput
{
public:
  LICInput(int width, int height, int textures = 1);
  int Width() const { return this->W; }
  int Height() const { return this->H; }
  int Textures() const { return this->Planes; }
  /// Floats from one vector row to the next, and from one texture row to the next.
  std::int64_t VectorStride() const { return 2 * this->TextureStride(); }
  std::int64_t TextureStride() const { return std::int64_t{ this->W } + 1; }
  float* VectorRow(int j) { return this->Vectors.get() + j * this->VectorStride(); }
  float* TextureRow(int j, int k = 0)
  {
    return this->Texture.get() + k * this->PlaneStride() + j * this->TextureStride();
  }
  /// Write the (one) texture as FillWhiteNoise (Noise.h) would for this window, whose
  /// pixel (0, 0) is global pixel (originX, originY); the LIC then knows it is finite and
  /// need not check it.
  void FillTextureWithWhiteNoise(
    std::int64_t originX, std::int64_t originY, std::int64_t k, std::uint64_t seed);

private:
  friend bool ComputeLineIntegralConvolution(const LICWindow&, LICInput&, const LICParameters&,
    const LICRegion&, const std::vector<float*>&, const LICProgress&);
  std::int64_t PlaneStride() const { return this->TextureStride() * (std::int64_t{ this->H } + 1); }
  int W = 0, H = 0, Planes = 1;
  /// (W + 1) x (H + 1) a texture: the last column and row are the padding the tracers read.
  std::unique_ptr<float[]> Vectors, Texture;
  bool TextureFinite = false; ///< known to hold no NaN or infinity
  bool Finished = false;
};

/**
 * Line integral convolution of `texture` along `vectors` over `region` of `window`.
 *
 * @param vectors 2 * W * H floats (vx, vy interleaved), index units.
 * @param texture W * H floats.
 * @param output  W * H floats; only the pixels inside `region` are written.
 * @return false if aborted or the arguments are invalid.
 *
 * With Iterations > 1 the intermediate passes cover the whole window; only the
 * last one is restricted to `region`. Runs in parallel with cv::parallel_for_; the
 * result does not depend on the number of threads.
 */
bool ComputeLineIntegralConvolution(const LICWindow& window, const float* vectors,
  const float* texture, const LICParameters& parameters, const LICRegion& region, float* output,
  const LICProgress& progress = LICProgress());

/**
 * Several textures (at most LICMaxTextures, W * H floats each) along the same
 * streamlines: output k is, bit for bit, what texture k alone would give, but each
 * streamline is traced once for all of them (at 962 x 642, two textures cost 1.3 times
 * one per pixel and 1.7 times with streamline reuse; three 1.5 and 1.8 times).
 * For the layers of a colour pencil drawing, or the channels of a colour texture.
 */
bool ComputeLineIntegralConvolution(const LICWindow& window, const float* vectors,
  const std::vector<const float*>& textures, const LICParameters& parameters,
  const LICRegion& region, const std::vector<float*>& outputs,
  const LICProgress& progress = LICProgress());

/// The same from an LICInput of the window's size, which it finishes and spends; false
/// also if the input does not match the window or was spent already.
bool ComputeLineIntegralConvolution(const LICWindow& window, LICInput& input,
  const LICParameters& parameters, const LICRegion& region, float* output,
  const LICProgress& progress = LICProgress());

/// The same for an LICInput of several textures: one output per texture.
bool ComputeLineIntegralConvolution(const LICWindow& window, LICInput& input,
  const LICParameters& parameters, const LICRegion& region, const std::vector<float*>& outputs,
  const LICProgress& progress = LICProgress());

/// True if this CPU and build can run `tracer` (Fastest and Portable always can).
bool LICHasTracer(LICTracer tracer);

/**
 * The tracer LICTracer::Fastest stands for: the one ACCENTPENCIL_LIC_TRACER names
 * (portable, sse41, avx2 or avx512) if this CPU and build have it, else the faster of the
 * two widest they have in a calibration run once per process (a few milliseconds; the
 * only one if there is one, the portable one if there is none). Which is fastest
 * depends on the micro-architecture, not only on the instruction set; all give the same
 * bits, so the choice changes the time, never the picture.
 */
LICTracer LICFastestTracer();

/// How LICFastestTracer chose, for a log line (e.g. "calibrated (avx512 2.1 ms, ...)").
const char* LICTracerChoice();

/// The best of `runs` times, in ms, of a per-pixel LIC (box 21, RK2) of a width x height
/// swirl with `tracer` on every thread: what the calibration compares and the benchmark
/// prints. -1 if the CPU or build lacks the tracer.
double LICTracerTime(LICTracer tracer, int width, int height, int runs);

} // namespace core
} // namespace accentpencil

#endif
