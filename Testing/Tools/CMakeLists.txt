# The command-line tools, end to end: every example scene renders with the
# reference, spt-compare measures, and bad input gives a clear error and a
# non-zero exit (never a crash).
set(_work "${CMAKE_CURRENT_BINARY_DIR}/work")
file(MAKE_DIRECTORY "${_work}")

function (spt_add_cli_test name)
  # CLOSE_TO TEST.(vti|png) REFERENCE.vti MAX_RMSE: the image's content against the
  # reference (ExpectRun.cmake's EXPECT_CLOSE): an all-black image fails.
  cmake_parse_arguments(PARSE_ARGV 1 arg "FAIL;NONGL" "OUTPUT" "COMMAND;FILES;FIXTURES;CLOSE_TO")
  string(REPLACE ";" "|" files "${arg_FILES}")
  set(close_args)
  if (arg_CLOSE_TO)
    string(REPLACE ";" "|" close "${arg_CLOSE_TO}")
    set(close_args "-DCOMPARE=$<TARGET_FILE:spt-compare>" "-DEXPECT_CLOSE=${close}")
  endif ()
  set(success ON)
  if (arg_FAIL)
    set(success OFF)
  endif ()
  add_test(NAME "Tools.${name}"
    COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${arg_COMMAND}" "-DEXPECT_SUCCESS=${success}"
            "-DEXPECT_OUTPUT=${arg_OUTPUT}" "-DEXPECT_FILES=${files}" ${close_args}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectRun.cmake")
  set_tests_properties("Tools.${name}" PROPERTIES
    ENVIRONMENT "SPT_RENDER_WINDOW=osmesa;SPT_DATA_DIR=${SPT_DATA_DIR}"
    FIXTURES_REQUIRED "${arg_FIXTURES}")
  if (arg_NONGL)
    # Needs no GL: also run under AddressSanitizer/UBSan by scripts/sanitize.
    set_tests_properties("Tools.${name}" PROPERTIES LABELS nongl)
  endif ()
endfunction ()

# Every example scene, small, with the reference.
file(GLOB _scenes "${CMAKE_SOURCE_DIR}/Examples/Scenes/*.json")
foreach (scene IN LISTS _scenes)
  get_filename_component(name "${scene}" NAME_WE)
  spt_add_cli_test("RenderReference.${name}" NONGL
    COMMAND $<TARGET_FILE:spt-render> "${scene}" --method reference --size 40x32
            -o "${_work}/${name}.png" --raw "${_work}/${name}.vti"
    OUTPUT "reference 40x32 in"
    FILES "${_work}/${name}.png" "${_work}/${name}.vti"
    CLOSE_TO "${_work}/${name}.vti" "${_work}/${name}.vti" 0) # covers some pixels
  set_tests_properties("Tools.RenderReference.${name}" PROPERTIES
    FIXTURES_SETUP "raw-${name}")
endforeach ()

spt_add_cli_test(CompareWithItself NONGL
  COMMAND $<TARGET_FILE:spt-compare> "${_work}/spx.vti" "${_work}/spx.vti"
  OUTPUT "colour RMSE \\(R, G, B together\\): 0\n" FIXTURES raw-spx)
spt_add_cli_test(CompareDifferentImages NONGL
  COMMAND $<TARGET_FILE:spt-compare> "${_work}/spx.vti" "${_work}/post_small.vti"
  OUTPUT "all pixels \\(1280 pixels\\).*colour RMSE \\(R, G, B together\\): ([1-9]|0\\.0*[1-9])"
  FIXTURES raw-spx raw-post_small)
spt_add_cli_test(CompareMaskRegion NONGL
  COMMAND $<TARGET_FILE:spt-compare> "${_work}/spx.vti" "${_work}/post_small.vti"
          --mask "${_work}/spx.vti"
  OUTPUT "mask \\(" FIXTURES raw-spx raw-post_small)
spt_add_cli_test(CompareMissingFile FAIL NONGL
  COMMAND $<TARGET_FILE:spt-compare> "${_work}/spx.vti" "${_work}/nothing.vti"
  OUTPUT "file not found: .*nothing.vti" FIXTURES raw-spx)
spt_add_cli_test(RenderVTKProjectedTetrahedra
  COMMAND $<TARGET_FILE:spt-render> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json"
          --method vtk-pt --size 40x32 -o "${_work}/spx-pt.png" --raw "${_work}/spx-pt.vti"
  FILES "${_work}/spx-pt.png" "${_work}/spx-pt.vti"
  CLOSE_TO "${_work}/spx-pt.vti" "${_work}/spx.vti" 0.06 FIXTURES raw-spx)
# No render the user did not ask for: spt-render counts the window's renders
# (its EndEvent) and prints them. spt: one; with surfaces and --raw, a second
# one without the volumes (the float image's background); vtk-pt: a warm-up
# frame first (VTK 9.1 draws nothing in a fresh window's first). A capture
# that renders the window again (vtkWindowToImageFilter's default) adds one.
foreach (case IN ITEMS
    "spt|spx|-o|1 window render,"
    "spt-raw|spx|--raw|1 window render,"
    "surfaces|bluntfin-surface|-o|1 window render,"
    "surfaces-raw|bluntfin-surface|--raw|2 window renders,"
    "vtk-pt|spx|-o|2 window renders,")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 scene)
  list(GET parts 2 output)
  list(GET parts 3 renders)
  set(method spt)
  if (name STREQUAL "vtk-pt")
    set(method vtk-pt)
  endif ()
  set(file "${_work}/renders-${name}.png")
  # The image's content against the reference: the float image where --raw
  # wrote one, else the PNG (8-bit: its rounding adds at most 0.002). A --raw
  # in the PNG cases would change the count they check.
  set(limit 0.04)
  set(estimator)
  if (name STREQUAL "vtk-pt")
    set(limit 0.06) # as RenderVTKProjectedTetrahedra
  else ()
    # Named, never the default: the bound was measured with this estimator.
    set(estimator --estimator stratified-coverage)
  endif ()
  if (output STREQUAL "--raw")
    set(file "${_work}/renders-${name}.vti")
  endif ()
  set(close CLOSE_TO "${file}" "${_work}/${scene}.vti" ${limit} FIXTURES "raw-${scene}")
  spt_add_cli_test("RenderCountsWindowRenders.${name}"
    COMMAND $<TARGET_FILE:spt-render> "${CMAKE_SOURCE_DIR}/Examples/Scenes/${scene}.json"
            --method ${method} --size 40x32 --repetitions 4 ${estimator} ${output} "${file}"
    OUTPUT "${method} 40x32 in [0-9.]+ s \\(window, uploads, ${renders} read-back\\)"
    FILES "${file}" ${close})
endforeach ()

# Bad input.
add_executable(sptMakeBadInputs MakeBadInputs.cxx)
target_link_libraries(sptMakeBadInputs PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS sptMakeBadInputs MODULES VTK::IOXML)
set(_bad "${CMAKE_CURRENT_BINARY_DIR}/bad")
file(MAKE_DIRECTORY "${_bad}")
add_test(NAME Tools.MakeBadInputs COMMAND sptMakeBadInputs "${_bad}")
set_tests_properties(Tools.MakeBadInputs PROPERTIES FIXTURES_SETUP bad-inputs LABELS nongl)

spt_add_cli_test(BadInput.GoodControl NONGL
  COMMAND $<TARGET_FILE:spt-render> "${_bad}/good.json" --method reference -o "${_bad}/good.png"
  FILES "${_bad}/good.png" FIXTURES bad-inputs)
spt_add_cli_test(BadInput.GoodControlSPT
  COMMAND $<TARGET_FILE:spt-render> "${_bad}/good.json" --method spt -o "${_bad}/good-spt.png"
  FILES "${_bad}/good-spt.png" FIXTURES bad-inputs)
spt_add_cli_test(RenderStochastic
  COMMAND $<TARGET_FILE:spt-render> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json"
          --method spt --size 40x32 --repetitions 8 --depth-mode middle --seed 3
          --estimator stratified-coverage -o "${_work}/spx-spt.png" --raw "${_work}/spx-spt.vti"
  OUTPUT "spt 40x32 in" FILES "${_work}/spx-spt.png" "${_work}/spx-spt.vti"
  CLOSE_TO "${_work}/spx-spt.vti" "${_work}/spx.vti" 0.03 FIXTURES raw-spx)
foreach (case_and_message IN ITEMS
    "missing-file|volumes\\[0\\]\\.file: file not found: .*no-such-file.vtu"
    "missing-array|no point array named 'no-such-array'; the grid has: 's' \\(point\\)"
    "empty|the grid has no cells"
    "points-only|the grid has no cells"
    "nan|no cell has finite scalars"
    "text|array 'words' is not numeric"
    "quadratic|unsupported cell type\\(s\\): vtkQuadraticTetra"
    "malformed|not valid JSON"
    "typo|volumes\\[0\\]\\.opacty: unknown key"
    "surface-opacity|surfaces\\[0\\]\\.opacity: must lie in \\[0, 1\\]"
    "shade-typo|volumes\\[0\\]\\.shade\\.ambiant: unknown key"
    "clip-zero-normal|clip\\[0\\]\\.normal: must not be zero")
  string(REPLACE "|" ";" parts "${case_and_message}")
  list(GET parts 0 case)
  list(GET parts 1 message)
  foreach (method IN ITEMS reference spt)
    set(nongl)
    if (method STREQUAL "reference")
      set(nongl NONGL)
    endif ()
    spt_add_cli_test("BadInput.${method}.${case}" FAIL ${nongl}
      COMMAND $<TARGET_FILE:spt-render> "${_bad}/${case}.json" --method ${method}
              -o "${_bad}/${case}-${method}.png"
      OUTPUT "${message}" FIXTURES bad-inputs)
  endforeach ()
endforeach ()
# Several volumes: one shared buffer (spt), one vtkVolume each (vtk-pt).
# spt's estimator is named, never the default: the bounds were measured with it.
foreach (method IN ITEMS spt vtk-pt)
  set(estimator)
  if (method STREQUAL "spt")
    set(estimator --estimator stratified-coverage)
  endif ()
  spt_add_cli_test("RenderSeveralVolumes.${method}"
    COMMAND $<TARGET_FILE:spt-render> "${CMAKE_SOURCE_DIR}/Examples/Scenes/bluntfin-post.json"
            --method ${method} --size 40x32 --repetitions 4 ${estimator}
            -o "${_work}/bluntfin-post-${method}.png" --raw "${_work}/bluntfin-post-${method}.vti"
    OUTPUT "${method} 40x32 in"
    FILES "${_work}/bluntfin-post-${method}.png" "${_work}/bluntfin-post-${method}.vti"
    CLOSE_TO "${_work}/bluntfin-post-${method}.vti" "${_work}/bluntfin-post.vti" 0.08
    FIXTURES raw-bluntfin-post)
endforeach ()
# Translucent surfaces: in the mapper's buffer (spt), by VTK's
# depth peeling next to projected tetrahedra (vtk-pt).
foreach (method IN ITEMS spt vtk-pt)
  set(estimator)
  if (method STREQUAL "spt")
    set(estimator --estimator stratified-coverage)
  endif ()
  spt_add_cli_test("RenderTranslucentSurface.${method}"
    COMMAND $<TARGET_FILE:spt-render> "${CMAKE_SOURCE_DIR}/Examples/Scenes/post_small-plane.json"
            --method ${method} --size 40x32 --repetitions 4 ${estimator}
            -o "${_work}/post_small-plane-${method}.png"
            --raw "${_work}/post_small-plane-${method}.vti"
    OUTPUT "${method} 40x32 in"
    FILES "${_work}/post_small-plane-${method}.png" "${_work}/post_small-plane-${method}.vti"
    CLOSE_TO "${_work}/post_small-plane-${method}.vti" "${_work}/post_small-plane.vti" 0.1
    FIXTURES raw-post_small-plane)
endforeach ()
spt_add_cli_test(BadInput.MissingScene FAIL NONGL
  COMMAND $<TARGET_FILE:spt-render> "${_bad}/no-such-scene.json" --method reference -o "${_bad}/x.png"
  OUTPUT "cannot open scene file .*no-such-scene.json")
# --estimator: the paper's plain estimator by name; an unknown name lists the valid ones.
spt_add_cli_test(RenderEstimatorPlain
  COMMAND $<TARGET_FILE:spt-render> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json"
          --method spt --size 40x32 --repetitions 2 --estimator plain -o "${_work}/spx-plain.png"
          --raw "${_work}/spx-plain.vti"
  OUTPUT "spt 40x32 in" FILES "${_work}/spx-plain.png"
  CLOSE_TO "${_work}/spx-plain.vti" "${_work}/spx.vti" 0.09 FIXTURES raw-spx)
spt_add_cli_test(BadInput.Estimator FAIL
  COMMAND $<TARGET_FILE:spt-render> "${_bad}/good.json" --method spt --estimator magic -o "${_bad}/x.png"
  OUTPUT "unknown --estimator 'magic'; valid: plain, stratified, coverage, stratified-coverage")
spt_add_cli_test(BadInput.Usage FAIL NONGL
  COMMAND $<TARGET_FILE:spt-render> "${_bad}/good.json" --method magic -o "${_bad}/x.png"
  OUTPUT "--method must be reference, spt, vtk-pt or cpu-exact")
# The exact CPU mapper through both tools: spt-render's image, and spt-bench's
# rows on two coincident volumes (one thread and every core) with RMSE 0.0000
# against the reference (the table's four decimals) and the camera-move note.
spt_add_cli_test(RenderExactCPU
  COMMAND $<TARGET_FILE:spt-render> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json"
          --method cpu-exact --size 40x32 -o "${_work}/spx-cpu-exact.png"
          --raw "${_work}/spx-cpu-exact.vti"
  OUTPUT "cpu-exact 40x32 in" FILES "${_work}/spx-cpu-exact.png"
  CLOSE_TO "${_work}/spx-cpu-exact.vti" "${_work}/spx.vti" 0.005 FIXTURES raw-spx)
spt_add_cli_test(BenchExactCPU
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/coarse-blobs.json"
          --size 32x32 --methods cpu-exact,cpu-exact-1thread --frames 1
          --cache "${_work}/bench-cache"
  OUTPUT "\\| cpu-exact \\| - \\| - \\| - \\| 2 \\| 640 \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| 0.0000. \\|.*after a camera move.*\\| cpu-exact-1thread \\| - \\| - \\| - \\| 2 \\| 640 \\|.* 0.0000. \\|.*threads 1;")

# The benchmark, small: every method, a table and a CSV; the reference
# (cached) and --split on a one-volume scene; spt rows give their ratio to
# spt-raster (the raster limit) and memory per cell. vtk-resample on two volumes goes
# through the GPU ray caster's vtkMultiVolume (its row must say so); --images
# writes each row's frame (the method refuses a frame that drew nothing).
# Median, min, max, RMSE, PSNR, overlap RMSE, x raster, GPU and host B/cell
# (CMake's regex has no {n}).
string(REPEAT " [0-9.]+ \\|" 9 _nine_numbers)
spt_add_cli_test(Bench
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/coarse-blobs.json"
          --size 32x32 --methods spt,spt-raster,vtk-pt,vtk-zsweep,vtk-raycast,vtk-resample
          --repetitions 1,4 --resample-dims 24 --depth-modes sampled,front --frames 1
          --estimators stratified-coverage --cache "${_work}/bench-cache" --csv "${_work}/bench.csv" --plot "${_work}/bench.png"
          --images "${_work}/bench-images" --progressive
  OUTPUT "\\| spt \\| Front \\| stratified-coverage \\| 4 \\| 2 \\| 640 \\|${_nine_numbers} - \\|.*\\| spt-raster \\| - \\| - \\| 4 \\| 2 \\| 640 \\|.*\\| vtk-raycast \\| - \\| - \\| - \\| 2 \\|.*\\| vtk-resample \\| - \\| - \\| - \\| 2 \\| 640 \\| [0-9.]+ \\|.*24x24x24 images, vtkMultiVolume.*spt curve against.*\\| Sampled \\| stratified-coverage \\| vtk-resample \\|.*\\| 0.0050 \\| "
  FILES "${_work}/bench.csv" "${_work}/bench.png" "${_work}/bench-images/vtk-resample-v2-640.png")
set_tests_properties(Tools.Bench PROPERTIES FIXTURES_SETUP bench-cache)
# The rows read back from that CSV: the same table, and the plot redrawn.
spt_add_cli_test(BenchFromCsv
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/coarse-blobs.json"
          --size 32x32 --from-csv "${_work}/bench.csv" --plot "${_work}/bench-replot.png"
  OUTPUT "\\| spt \\| Sampled \\| stratified-coverage \\| 1 \\|.*\\| spt-raster \\| - \\| - \\| 4 \\| 2 \\| 640 \\|.*\\| vtk-resample \\| - \\| - \\| - \\| 2 \\| 640 \\|.*vtkMultiVolume"
  FILES "${_work}/bench-replot.png" FIXTURES bench-cache)
spt_add_cli_test(BenchSplit
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json"
          --size 32x32 --methods spt,vtk-pt,vtk-resample --resample-dims 16 --repetitions 2
          --split 1,3 --frames 1 --cache "${_work}/bench-cache"
  OUTPUT "\\| spt \\| Sampled \\| track-length \\| 2 \\| 3 \\|.*\\| vtk-pt \\| - \\| - \\| - \\| 3 \\|.*vtk-resample is not split \\(--split 3\\)")
# Cell-count growth: spx's tetrahedra refined once (x 8), the exponent per method.
spt_add_cli_test(BenchSubdivide
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json"
          --size 32x32 --methods spt,vtk-pt,vtk-resample --resample-dims 16 --repetitions 2
          --subdivide 0,1 --frames 1 --cache "${_work}/bench-cache"
  OUTPUT "\\| spt \\| Sampled \\| track-length \\| 2 \\| 1 \\| 103488 \\|.*fitted exponent.*\\| spt \\| Sampled \\| 2 \\| 12936 / 103488 \\| [0-9.]+ / [0-9.]+ \\| [0-9.-]+ \\|.*\\| vtk-resample \\| - \\| - \\| 12936 / 103488 \\|")
# The scene's "shade" and "clip" through the tools, on the shaded and clipped
# spx: spt-render's cpu-exact and spt images against its reference (measured
# 8e-9 and 0.012; the same scene unclipped is 0.058 away, unshaded and
# unclipped 0.11); spt-bench's --split parts get the scene's planes
# (cpu-exact's RMSE 0 against the clipped reference, 0.067 without them),
# and vtk-resample the scene's shading (its note says so).
foreach (case IN ITEMS "cpu-exact|0.005" "spt|0.03|--repetitions|8|--estimator|stratified-coverage")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 method)
  list(GET parts 1 limit)
  set(extra)
  list(LENGTH parts count)
  if (count GREATER 2)
    list(SUBLIST parts 2 -1 extra)
  endif ()
  spt_add_cli_test("RenderShadedClipped.${method}"
    COMMAND $<TARGET_FILE:spt-render> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx-shaded-clip.json"
            --method ${method} --size 40x32 ${extra}
            -o "${_work}/spx-shaded-clip-${method}.png" --raw "${_work}/spx-shaded-clip-${method}.vti"
    OUTPUT "${method} 40x32 in"
    FILES "${_work}/spx-shaded-clip-${method}.vti"
    CLOSE_TO "${_work}/spx-shaded-clip-${method}.vti" "${_work}/spx-shaded-clip.vti" ${limit}
    FIXTURES raw-spx-shaded-clip)
endforeach ()
spt_add_cli_test(BenchShadedClipped
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx-shaded-clip.json"
          --size 32x32 --methods cpu-exact,vtk-resample --resample-dims 16 --split 1,2
          --frames 1 --cache "${_work}/bench-cache"
  OUTPUT "\\| vtk-resample \\|.*outside = sentinel, shaded \\|.*\\| cpu-exact \\| - \\| - \\| - \\| 2 \\| 12936 \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| 0.0000. \\|")
# spt-bench reads scenes with the same loader: an unknown key inside "shade" is its error too.
spt_add_cli_test(BenchBadInput.shade-typo FAIL
  COMMAND $<TARGET_FILE:spt-bench> "${_bad}/shade-typo.json" --methods cpu-exact --size 16x16
  OUTPUT "volumes\\[0\\]\\.shade\\.ambiant: unknown key" FIXTURES bad-inputs)
spt_add_cli_test(BenchBadResampleDimensions FAIL
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json"
          --methods vtk-resample --resample-dims 1x2
  OUTPUT "--resample-dims expects N or NxNxN")
spt_add_cli_test(BenchBadSubdivide FAIL
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json" --subdivide 3
  OUTPUT "--subdivide takes levels 0, 1 or 2")
# spt with its specializations off, one at a time and all: a row each, with
# its time as a ratio to spt's.
spt_add_cli_test(BenchSpecializations
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/coarse-blobs.json"
          --size 32x32
          --methods spt,spt-no-culling,spt-no-variants,spt-no-direct,spt-no-region,spt-no-cache,spt-general
          --repetitions 1 --frames 1 --cache "${_work}/bench-cache"
  OUTPUT "\\| spt-no-cache \\| Sampled \\| track-length \\| 1 \\|.*x spt's time.*\\| spt-general \\| Sampled \\| track-length \\| 1 \\|.*x spt's time"
  FIXTURES bench-cache)
# The estimators side by side: a row each, and each one's RMSE and time as
# ratios to plain's (at the same LR, and at the same time on plain's curve).
spt_add_cli_test(BenchEstimators
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/coarse-blobs.json"
          --size 32x32 --methods spt --repetitions 1,4,16 --frames 1
          --estimators plain,stratified,coverage,stratified-coverage --cache "${_work}/bench-cache"
  OUTPUT "\\| spt \\| Sampled \\| plain \\| 16 \\|.*\\| spt \\| Sampled \\| stratified-coverage \\| 16 \\|.*estimators against plain.*\\| stratified \\| Sampled \\| 4 \\|.*\\| stratified-coverage \\| Sampled \\| 16 \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.*]+ \\|"
  FIXTURES bench-cache)
spt_add_cli_test(BenchBadEstimator FAIL
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json" --estimators plain,magic
  OUTPUT "unknown 'magic'; valid: plain, stratified, coverage, stratified-coverage")
spt_add_cli_test(BenchUsage FAIL
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/spx.json" --methods magic
  OUTPUT "unknown method magic")
spt_add_cli_test(BenchSplitNeedsOneVolume FAIL
  COMMAND $<TARGET_FILE:spt-bench> "${CMAKE_SOURCE_DIR}/Examples/Scenes/coarse-blobs.json"
          --split 2 --size 16x16 --cache "${_work}/bench-cache"
  OUTPUT "--split needs a scene of one volume")

# scripts/bench-gpu: with no nvidia-smi, and with a GPU (a stand-in
# nvidia-smi) but no X display for VTK's GLX window, it exits naming what is
# missing; with SPT_BENCH_GPU_ALLOW_SOFTWARE and SPT_BENCH_GPU_QUICK it runs
# end to end on llvmpipe (tiny runs, the spt-bench built here) and prints its
# table, through OSMesa and through GLX under Xvfb (the GPU's path).
set(_bench_gpu "${CMAKE_SOURCE_DIR}/scripts/bench-gpu")
spt_add_cli_test(BenchGpu.NoGPU FAIL
  COMMAND "${CMAKE_COMMAND}" -E env "SPT_BENCH_GPU_NVIDIA_SMI=${_work}/no-such-nvidia-smi"
          "${_bench_gpu}" --check-only
  OUTPUT "bench-gpu: missing: no NVIDIA GPU: .*no-such-nvidia-smi not found")
# No display: EGL, whose renderer here is llvmpipe, a software one: refused.
spt_add_cli_test(BenchGpu.NoDisplay FAIL
  COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY
          "SPT_BENCH_GPU_NVIDIA_SMI=${CMAKE_CURRENT_SOURCE_DIR}/FakeNvidiaSmi.sh"
          "SPT_BUILD_DIR=${CMAKE_BINARY_DIR}" "SPT_DATA_DIR=${SPT_DATA_DIR}"
          "${_bench_gpu}" --check-only
  OUTPUT "bench-gpu: missing: EGL on the NVIDIA GPU: EGL's renderer is 'llvmpipe")
set(_bench_gpu_quick SPT_BENCH_GPU_ALLOW_SOFTWARE=1 SPT_BENCH_GPU_QUICK=1
  "SPT_BUILD_DIR=${CMAKE_BINARY_DIR}")
set(_bench_gpu_table "NOT GPU numbers.*\\| \\(i\\) one repetition against the raster limit, 96x96 \\| spt Sampled LR 1 [0-9.]+ ms.*\\| \\(ii\\) error against time, 32x32, against vtk-resample \\|.*\\| \\(iii\\) progressive spt to vtk-pt's error, 32x32 \\|.*\\| \\(iv\\) cost exponent, 32x32, spt \\| cells 12936 / 103488, .*wall time")
spt_add_cli_test(BenchGpu.SoftwareQuick
  COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY ${_bench_gpu_quick}
          "SPT_BENCH_GPU_OUT=${_work}/bench-gpu-egl" "${_bench_gpu}" --no-build
  OUTPUT "SPT_RENDER_WINDOW=egl.*${_bench_gpu_table}")
set(_bench_gpu_tests Tools.BenchGpu.SoftwareQuick)
if (SPT_XVFB_RUN)
  spt_add_cli_test(BenchGpu.SoftwareQuickGLX
    COMMAND "${SPT_XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
            "${CMAKE_COMMAND}" -E env ${_bench_gpu_quick}
            "SPT_BENCH_GPU_OUT=${_work}/bench-gpu-glx" "${_bench_gpu}" --no-build
    OUTPUT "SPT_RENDER_WINDOW=glx.*${_bench_gpu_table}")
  list(APPEND _bench_gpu_tests Tools.BenchGpu.SoftwareQuickGLX)
endif ()
# Both write the reference cache in build/spt-bench-cache.
set_tests_properties(${_bench_gpu_tests} PROPERTIES RESOURCE_LOCK spt-bench-cache)

# Tiers (fast, slow, statistical, gl): cmake/SPTTestTiers.cmake.
spt_label_tests()
