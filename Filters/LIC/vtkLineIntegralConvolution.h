// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLineIntegralConvolution
 * @brief   CPU line integral convolution of a 2D image along a vector field.
 *
 * vtkLineIntegralConvolution convolves a texture along the streamlines of a vector
 * field defined on a 2D vtkImageData (in the XY, XZ or YZ plane) and adds the result
 * as a float point-data array (default name "LIC") to a copy of the input's arrays.
 * It needs no OpenGL context (unlike vtkImageDataLIC2D) and runs on all cores; on
 * x86-64 CPUs it traces 32 half-streamlines at a time in AVX-512, AVX2 or SSE4.1 vector
 * registers (picked at run time, see GetTracerName(); other CPUs run a portable tracer
 * that gives the same bits).
 *
 * Inputs:
 * - port 0: the image with the vector array, chosen with SetInputArrayToProcess(0, ...)
 *   (point data, 2 or 3 components; for 3 the two in-plane ones are used; the image
 *   spacing is respected, the direction matrix is ignored). Default: the active vectors.
 * - port 1 (optional): the texture to convolve, a point array of 1 to 4 components on
 *   the same whole extent, chosen with SetInputArrayToProcess(1, ...) (default: active
 *   scalars). Each component is convolved along the same streamlines, traced once (an
 *   RGB texture gives an RGB LIC, for 1.5-1.8 times the cost of one component).
 *   Without it, seeded white noise in [0, 1) is made inside: the noise of a pixel is a
 *   function of its global index and Seed, so any piece gets the noise of the whole.
 *
 * Each pixel's value is the kernel-weighted mean of the texture sampled (bilinearly)
 * along the streamline through it, KernelHalfLength steps of StepSize pixels each way,
 * normalised by the weights of the samples actually taken: a streamline that stops at
 * the domain edge or at a zero/NaN vector is not darkened. No NaN reaches the output.
 *
 * Streaming: RequestUpdateExtent pads the requested extent by the kernel's reach
 * (clamped to the whole extent), so the LIC of any piece equals the same region of the
 * whole-image LIC, bit for bit. Two settings need the whole image instead, and then
 * request the whole extent: Boundary = Periodic (streamlines wrap around) and any
 * ContrastEnhancement (it uses global statistics). The StreamlineReuse algorithm
 * works in tiles aligned to the global pixel grid and also gives piece- and
 * thread-independent results; it approximates PerPixel (see Algorithm).
 *
 * Planar surfaces: the input may also be a planar vtkPolyData (ParaView's Slice of a
 * volume, in any orientation) with a 3-component point vector array. The filter then
 * resamples the vectors (their in-plane part) onto an image in the surface's plane
 * (vtkProbeFilter), convolves there, samples the LIC back at the surface's points
 * (bilinearly) and returns the surface with the LIC array. The contrast enhancement
 * uses the statistics of the surface's points. See SliceResolution; the grid used is
 * reported in the output's field data array "LICSliceResolution". A texture input is
 * for images only. Each piece of a surface is resampled on its own (pieces of a split
 * slice meet with a seam).
 *
 * @sa vtkImageDataLIC2D
 */
#ifndef vtkLineIntegralConvolution_h
#define vtkLineIntegralConvolution_h

#include "AccentPencilLICModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class ACCENTPENCILLIC_EXPORT vtkLineIntegralConvolution : public vtkImageAlgorithm
{
public:
  static vtkLineIntegralConvolution* New();
  vtkTypeMacro(vtkLineIntegralConvolution, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The streamline tracer this CPU and build run: "AVX-512", "AVX2", "SSE4.1" or
   * "portable" (all give the same bits; for benchmarks and bug reports). It is the faster
   * of the two widest the CPU has in a calibration of a few milliseconds, once per
   * process, or the one the environment variable ACCENTPENCIL_LIC_TRACER names (portable,
   * sse41, avx2, avx512); GetTracerChoice() says which and the calibration's times.
   */
  static const char* GetTracerName();
  static const char* GetTracerChoice();

  enum KernelShapes
  {
    BOX = 0,
    TRIANGLE = 1,
    HANN = 2,
    GAUSSIAN = 3
  };
  enum Integrators
  {
    EULER = 0,
    RUNGE_KUTTA_2 = 1,
    RUNGE_KUTTA_4 = 2
  };
  enum VectorModes
  {
    VELOCITY = 0,
    ORIENTATION = 1
  };
  enum Boundaries
  {
    STOP = 0,
    PERIODIC = 1
  };
  enum ContrastEnhancements
  {
    NO_ENHANCEMENT = 0,
    MIN_MAX_STRETCH = 1,
    HISTOGRAM_EQUALIZATION = 2
  };
  enum Algorithms
  {
    PER_PIXEL = 0,
    STREAMLINE_REUSE = 1
  };

  /**
   * Connect the optional texture (port 1). Without it, internal white noise is used.
   */
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /**
   * Number of samples taken each way from the centre: the kernel has
   * 2 * KernelHalfLength + 1 samples and covers 2 * KernelHalfLength * StepSize pixels
   * of arc length. Default 10 (a 21-sample kernel).
   */
  vtkSetClampMacro(KernelHalfLength, int, 0, 1000);
  vtkGetMacro(KernelHalfLength, int);
  ///@}

  ///@{
  /**
   * Distance between samples along a streamline, in pixels. Default 1.
   */
  virtual void SetStepSize(double value); // refuses NaN, clamps to [0.01, 10.0]
  vtkGetMacro(StepSize, double);
  ///@}

  ///@{
  /**
   * Weighting of the samples along the streamline: BOX (default), TRIANGLE, HANN or
   * GAUSSIAN (sigma = KernelHalfLength / 2.5).
   */
  vtkSetClampMacro(KernelShape, int, BOX, GAUSSIAN);
  void SetKernelShapeToBox() { this->SetKernelShape(BOX); }
  void SetKernelShapeToTriangle() { this->SetKernelShape(TRIANGLE); }
  void SetKernelShapeToHann() { this->SetKernelShape(HANN); }
  void SetKernelShapeToGaussian() { this->SetKernelShape(GAUSSIAN); }
  vtkGetMacro(KernelShape, int);
  ///@}

  ///@{
  /**
   * Streamline integrator, each with bilinear interpolation of vectors and texture:
   * EULER, RUNGE_KUTTA_2 (midpoint, default) or RUNGE_KUTTA_4.
   */
  vtkSetClampMacro(Integrator, int, EULER, RUNGE_KUTTA_4);
  void SetIntegratorToEuler() { this->SetIntegrator(EULER); }
  void SetIntegratorToRungeKutta2() { this->SetIntegrator(RUNGE_KUTTA_2); }
  void SetIntegratorToRungeKutta4() { this->SetIntegrator(RUNGE_KUTTA_4); }
  vtkGetMacro(Integrator, int);
  ///@}

  ///@{
  /**
   * VELOCITY (default): a signed field. ORIENTATION: a sign-free line field (e.g. a
   * Gabor or structure-tensor orientation, or a polarization field): every vector
   * lookup is flipped to agree with the previous step, so fields whose sign jumps from
   * pixel to pixel still give smooth streamlines.
   */
  vtkSetClampMacro(VectorMode, int, VELOCITY, ORIENTATION);
  void SetVectorModeToVelocity() { this->SetVectorMode(VELOCITY); }
  void SetVectorModeToOrientation() { this->SetVectorMode(ORIENTATION); }
  vtkGetMacro(VectorMode, int);
  ///@}

  ///@{
  /**
   * On (default): steps of StepSize pixels whatever the vector's magnitude. Off: a step
   * is StepSize * |v| (v in pixels per unit, capped at 1), so slow flow gives short
   * streaks.
   */
  vtkSetMacro(NormalizeVectors, vtkTypeBool);
  vtkGetMacro(NormalizeVectors, vtkTypeBool);
  vtkBooleanMacro(NormalizeVectors, vtkTypeBool);
  ///@}

  ///@{
  /**
   * How many times the LIC is applied (each pass convolves the previous result),
   * which lengthens and smooths the streaks. Default 1.
   */
  vtkSetClampMacro(NumberOfIterations, int, 1, 16);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /**
   * STOP (default): streamlines end at the domain edge. PERIODIC: they wrap around
   * (for periodic simulations); the whole extent is then requested.
   */
  vtkSetClampMacro(Boundary, int, STOP, PERIODIC);
  void SetBoundaryToStop() { this->SetBoundary(STOP); }
  void SetBoundaryToPeriodic() { this->SetBoundary(PERIODIC); }
  vtkGetMacro(Boundary, int);
  ///@}

  ///@{
  /**
   * Contrast enhancement applied after the LIC: NO_ENHANCEMENT (default),
   * MIN_MAX_STRETCH or HISTOGRAM_EQUALIZATION, both to [0, 1]. Either needs global
   * statistics, so the whole extent is then requested.
   */
  vtkSetClampMacro(ContrastEnhancement, int, NO_ENHANCEMENT, HISTOGRAM_EQUALIZATION);
  void SetContrastEnhancementToNone() { this->SetContrastEnhancement(NO_ENHANCEMENT); }
  void SetContrastEnhancementToMinMaxStretch() { this->SetContrastEnhancement(MIN_MAX_STRETCH); }
  void SetContrastEnhancementToHistogramEqualization()
  {
    this->SetContrastEnhancement(HISTOGRAM_EQUALIZATION);
  }
  vtkGetMacro(ContrastEnhancement, int);
  ///@}

  ///@{
  /**
   * PER_PIXEL (default): every pixel integrates its own streamline (exact).
   * STREAMLINE_REUSE: FastLIC (Stalling & Hege 1995); long streamlines are traced once
   * and a running box sum serves every pixel they cross, so the cost hardly grows with
   * KernelHalfLength. Box kernel only; other shapes use PER_PIXEL.
   */
  vtkSetClampMacro(Algorithm, int, PER_PIXEL, STREAMLINE_REUSE);
  void SetAlgorithmToPerPixel() { this->SetAlgorithm(PER_PIXEL); }
  void SetAlgorithmToStreamlineReuse() { this->SetAlgorithm(STREAMLINE_REUSE); }
  vtkGetMacro(Algorithm, int);
  ///@}

  ///@{
  /**
   * STREAMLINE_REUSE only: samples traced past the kernel at each end of a streamline,
   * i.e. how many pixels along it one streamline serves. Default 96.
   */
  vtkSetClampMacro(StreamlineExtension, int, 0, 1000);
  vtkGetMacro(StreamlineExtension, int);
  ///@}

  ///@{
  /**
   * Seed of the internal white noise (used when no texture is connected). Default 1.
   */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Name of the output array. Default "LIC".
   */
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  ///@{
  /**
   * Threads to use (OpenCV's parallel_for_); 0 (default) uses all cores. The result
   * does not depend on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Planar-surface input only: the size in pixels of the image the surface is resampled
   * onto (along the plane's two in-plane axes). 0 (default, per axis): from the surface's
   * extent and its point spacing (the square root of its area per point, so a slice of an
   * image gets about the image's resolution), at most 8192.
   */
  vtkSetVector2Macro(SliceResolution, int);
  vtkGetVector2Macro(SliceResolution, int);
  ///@}

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  vtkLineIntegralConvolution();
  ~vtkLineIntegralConvolution() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  /// The planar-surface path of RequestData.
  int RequestSurfaceData(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  /// Warn when, with NormalizeVectors off, vectors are lost (beyond float) or so long
  /// that streamlines leave a `windowSize`-pixel image in one step.
  void WarnAboutSpeeds(double longest, vtkIdType beyondFloat, int windowSize);
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int KernelHalfLength = 10;
  double StepSize = 1.0;
  int KernelShape = BOX;
  int Integrator = RUNGE_KUTTA_2;
  int VectorMode = VELOCITY;
  vtkTypeBool NormalizeVectors = 1;
  int NumberOfIterations = 1;
  int Boundary = STOP;
  int ContrastEnhancement = NO_ENHANCEMENT;
  int Algorithm = PER_PIXEL;
  int StreamlineExtension = 96;
  int Seed = 1;
  char* OutputArrayName = nullptr;
  int NumberOfThreads = 0;
  int SliceResolution[2] = { 0, 0 };

private:
  vtkLineIntegralConvolution(const vtkLineIntegralConvolution&) = delete;
  void operator=(const vtkLineIntegralConvolution&) = delete;
};

#endif
