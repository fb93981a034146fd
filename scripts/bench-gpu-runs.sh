# The spt-bench runs of the GPU benchmark, shared by scripts/bench-gpu and the
# bundle's `run` (scripts/bundle-bench): source it, then call
#   spt_bench_gpu_runs QUICK   (QUICK: 1 for the tiny software check, else 0)
# which sets:
#   spt_bench_scene    the scene file's name (in Examples/Scenes)
#   spt_bench_raster   (i)   one repetition against the raster limit
#   spt_bench_curve    (ii, iii) error against time, progressive spt
#   spt_bench_growth   (iv)  the cost exponent
# each an array of spt-bench arguments (the scene, --cache and --csv excluded).
spt_bench_gpu_runs() {
  if [ "$1" = "1" ]; then
    spt_bench_scene=spx.json
    spt_bench_raster=(--size 96x96 --frames 1)
    spt_bench_curve=(--size 32x32 --repetitions 1,4 --frames 1 --resample-dims 24)
    spt_bench_growth=(--size 32x32 --frames 1)
  else
    spt_bench_scene=bluntfin.json
    spt_bench_raster=(--size 1024x1024 --frames 3)
    spt_bench_curve=(--size 256x256 --repetitions 1,4,16,64 --frames 3)
    spt_bench_growth=(--size 256x256 --frames 3)
  fi
  spt_bench_raster+=(--methods spt,spt-raster --repetitions 1)
  spt_bench_curve+=(--methods spt,vtk-pt,vtk-resample --progressive)
  spt_bench_growth+=(--methods spt,spt-raster,vtk-pt --repetitions 1 --subdivide 0,1)
}
