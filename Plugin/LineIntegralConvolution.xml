<ServerManagerConfiguration>
  <!-- The LIC for flow visualization: its own module (Filters/LIC), usable without the
       pencil drawing (ACCENTPENCIL_BUILD_PENCIL=OFF). -->
  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="AccentPencilLineIntegralConvolution"
                 class="vtkLineIntegralConvolution"
                 label="LIC (Line Integral Convolution)">
      <Documentation
        short_help="CPU line integral convolution of a 2D image along a vector field."
        long_help="Convolves a texture (seeded white noise, or a scalar image) along the streamlines of a vector field on a 2D image.">
        Line Integral Convolution draws a 2D vector field as streaks: each pixel is the
        kernel-weighted mean of a texture sampled along the streamline through it. It runs
        on the CPU on all cores (no OpenGL context needed), works on images in the XY, XZ or
        YZ plane, or directly on the output of Slice (any orientation: the slice is
        resampled onto an image in its plane, see Slice Resolution, and the LIC comes back
        on the slice), respects the image spacing, and adds a float
        point array (default "LIC") to the input's arrays. Streaming and MPI runs give the
        same picture as a single run: every piece is padded by what the kernel can reach.
        Periodic boundaries and contrast enhancement need the whole image.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_vectors" attribute_type="point" number_of_components="2,3"/>
        <Documentation>A 2D image with a point-data vector array (2 or 3 components), or a planar surface (the output of Slice, any orientation) with a 3-component point vector array.</Documentation>
      </InputProperty>
      <InputProperty name="Texture" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_texture" attribute_type="point" number_of_components="1,2,3,4"/>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional texture to convolve: an image on the same extent with a
        point array of 1 to 4 components (each is convolved along the same streamlines: an
        RGB image gives an RGB LIC). Without it, seeded white noise is used.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Vectors" label="Vectors" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_vectors">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The vector field to convolve along (point data, 2 or 3 components; with 3, the two in the image plane are used).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TextureArray" label="Texture Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" panel_visibility="advanced"
                            default_values_delimiter=";" default_values="1;0;0;0;" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_texture">
          <RequiredProperties>
            <Property name="Texture" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The array of the Texture input to convolve (1 to 4 components). Empty (default): the texture's active scalars.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="KernelHalfLength" label="Kernel Half Length" command="SetKernelHalfLength"
                         number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Samples taken each way from the pixel along its streamline: the kernel has 2 L + 1 samples and spans 2 L x Step Size pixels. Default 10 (21 samples).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StepSize" label="Step Size" command="SetStepSize"
                            number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.01" max="10"/>
        <Documentation>Distance between samples along a streamline, in pixels. Default 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KernelShape" label="Kernel Shape" command="SetKernelShape"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Box"/>
          <Entry value="1" text="Triangle"/>
          <Entry value="2" text="Hann"/>
          <Entry value="3" text="Gaussian"/>
        </EnumerationDomain>
        <Documentation>Weighting of the samples along the streamline. Box (default) weighs all samples equally; Triangle, Hann and Gaussian (sigma = L / 2.5) fall off with distance.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VectorMode" label="Vector Mode" command="SetVectorMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Velocity"/>
          <Entry value="1" text="Orientation"/>
        </EnumerationDomain>
        <Documentation>Velocity (default): a signed field. Orientation: a sign-free line field (eigenvectors, Gabor or polarization orientations): each lookup is flipped to agree with the previous step.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ContrastEnhancement" label="Contrast Enhancement" command="SetContrastEnhancement"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Min-Max Stretch"/>
          <Entry value="2" text="Histogram Equalization"/>
        </EnumerationDomain>
        <Documentation>Contrast enhancement after the convolution, to [0, 1]. It needs global statistics, so the whole image is requested when it is on. Default here Histogram Equalization, which reads well on screen (the VTK class defaults to None, the raw convolution).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfIterations" label="Number Of Iterations" command="SetNumberOfIterations"
                         number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>How many times the convolution is applied to its own result; more passes give longer, smoother streaks. Default 1.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" label="Seed" command="SetSeed"
                         number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>Seed of the internal white noise (used without a Texture input). The same seed always gives the same picture.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Integrator" label="Integrator" command="SetIntegrator"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Euler"/>
          <Entry value="1" text="Runge-Kutta 2"/>
          <Entry value="2" text="Runge-Kutta 4"/>
        </EnumerationDomain>
        <Documentation>Streamline integrator; all interpolate vectors and texture bilinearly. Default Runge-Kutta 2 (midpoint).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalizeVectors" label="Normalize Vectors" command="SetNormalizeVectors"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>On (default): every step is Step Size pixels long. Off: a step is Step Size x |v| (v in pixels per unit, capped at 1), so slow flow draws short streaks.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Boundary" label="Boundary" command="SetBoundary"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Stop"/>
          <Entry value="1" text="Periodic"/>
        </EnumerationDomain>
        <Documentation>Stop (default): streamlines end at the edge of the image. Periodic: they wrap around (periodic simulations); the whole image is then requested.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Algorithm" label="Algorithm" command="SetAlgorithm"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Per Pixel (exact)"/>
          <Entry value="1" text="Streamline Reuse (FastLIC)"/>
        </EnumerationDomain>
        <Documentation>Per Pixel (default): every pixel integrates its own streamline. Streamline Reuse: FastLIC (Stalling and Hege 1995), long streamlines serve every pixel they cross with a running box sum; much faster for long kernels, a close approximation; Box kernel only.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StreamlineExtension" label="Streamline Extension" command="SetStreamlineExtension"
                         number_of_elements="1" default_values="96" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Algorithm" value="1"/>
        </Hints>
        <Documentation>Streamline Reuse only: samples traced past the kernel at each end, i.e. how many pixels one streamline serves. Default 96.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SliceResolution" label="Slice Resolution" command="SetSliceResolution"
                         number_of_elements="2" default_values="0 0">
        <Hints>
          <PropertyWidgetDecorator type="InputDataTypeDecorator" mode="visibility" name="vtkPolyData"/>
        </Hints>
        <Documentation>For a slice (planar surface) input: the size in pixels of the image the slice is resampled onto, along its two in-plane axes. 0 (default): from the slice's extent and its point spacing (about the resolution of the data it was cut from), at most 8192.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName" label="Output Array Name" command="SetOutputArrayName"
                            number_of_elements="1" default_values="LIC" panel_visibility="advanced">
        <Documentation>Name of the output array. Default LIC.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Threads to use; 0 (default) uses all cores. The picture does not depend on it.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Kernel">
        <Property name="KernelHalfLength"/>
        <Property name="StepSize"/>
        <Property name="KernelShape"/>
        <Property name="NumberOfIterations"/>
      </PropertyGroup>
      <PropertyGroup label="Field">
        <Property name="VectorMode"/>
        <Property name="NormalizeVectors"/>
        <Property name="Integrator"/>
        <Property name="Boundary"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="SliceResolution"/>
        <Property name="ContrastEnhancement"/>
        <Property name="Seed"/>
        <Property name="OutputArrayName"/>
      </PropertyGroup>
      <PropertyGroup label="Performance">
        <Property name="Algorithm"/>
        <Property name="StreamlineExtension"/>
        <Property name="NumberOfThreads"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="AccentPencil"/>
        <AccentPencilDisplay colors="grey"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
