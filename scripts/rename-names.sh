#!/usr/bin/env bash
# One spelling for one idea, and "exact" only for what is exact. The renames
# as one mechanical pass over the tracked sources, tests and docs, so that it
# can be run again after merging a branch that still uses the old names
# (idempotent: a second run changes nothing).
#
#   GetHostMemoryBytes               -> GetHostMemoryInBytes (as GetGPUMemoryInBytes)
#   GetEnsembleImage                 -> GetLastImage (both mappers' last image)
#   the particle depth mode Exact    -> Sampled (SetDepthModeToSampled, "sampled"
#                                       on the command line, "Sampled" in ParaView)
#   the coverage estimators' "exact  -> "analytic coverage" (UsesAnalyticCoverage,
#   coverage"                           SPT_ANALYTIC_COVERAGE, the analytic-coverage pass)
#
# vtkExactTetrahedraMapper, the exact integrator and the exact reference keep
# their names: they are exact. spt-render and spt-bench still accept the old
# depth-mode spelling "exact" with a deprecation warning (by hand, not here).
#
#   scripts/rename-names.sh        (from anywhere in the checkout)
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"

mapfile -t files < <(git ls-files -- '*.cxx' '*.h' '*.txx' '*.glsl' '*.py' '*.xml' '*.md' \
  '*.txt' '*.cmake' '*.json' '*.sh' | grep -v '^scripts/rename-names\.sh$')

sed -i -E \
  -e 's/GetHostMemoryBytes/GetHostMemoryInBytes/g' \
  -e 's/GetEnsembleImage/GetLastImage/g' \
  -e 's/UsesExactCoverage/UsesAnalyticCoverage/g' \
  -e 's/SPT_EXACT_COVERAGE/SPT_ANALYTIC_COVERAGE/g' \
  -e 's/ExactCoverage/AnalyticCoverage/g' \
  -e 's/exact-coverage/analytic-coverage/g; s/Exact-coverage/Analytic-coverage/g' \
  -e 's/exact coverage/analytic coverage/g; s/Exact coverage/Analytic coverage/g' \
  -e 's/SetDepthModeToExact/SetDepthModeToSampled/g' \
  -e 's/\b(vtkStochasticTetrahedraMapper|Mapper)(::|\.)Exact\b/\1\2Sampled/g' \
  -e 's/ExactDepthSamplesTheNearestParticle/SampledDepthIsTheNearestParticle/g' \
  "${files[@]}"

# The depth mode's own definition, name and spellings.
sed -i -E \
  -e 's/^(    )Exact = 0, ([/][/][/]< sampled depth)/\1Sampled = 0, \2/' \
  -e 's/vtkSetClampMacro\(DepthMode, int, Exact, Back\)/vtkSetClampMacro(DepthMode, int, Sampled, Back)/' \
  -e 's/int DepthMode = Exact;/int DepthMode = Sampled;/' \
  -e 's/this->SetDepthMode\(Exact\)/this->SetDepthMode(Sampled)/' \
  -e 's/inside its segment: Exact \(the/inside its segment: Sampled (the/' \
  -e 's/Particle depth rule; Exact by default/Particle depth rule; Sampled by default/' \
  Rendering/Stochastic/vtkStochasticTetrahedraMapper.h
sed -i -E -e 's/^(    case )Exact:/\1Sampled:/' -e 's/return "Exact";/return "Sampled";/' \
  Rendering/Stochastic/vtkStochasticTetrahedraMapper.cxx
sed -i -E -e 's/<Entry value="0" text="Exact" \/>/<Entry value="0" text="Sampled" \/>/' \
  ParaView/Views/StochasticTetra.xml
sed -i -E \
  -e 's/\["Exact", "Front", "Middle", "Back"\]/["Sampled", "Front", "Middle", "Back"]/g' \
  -e 's/DepthMode offers Exact, Front/DepthMode offers Sampled, Front/' \
  -e 's/display\.DepthMode = "Exact"/display.DepthMode = "Sampled"/' \
  ParaView/Testing/Python/TestPropertyPanel.py ParaView/Testing/Python/TestStochasticVolume.py \
  ParaView/Testing/Python/sptpvtest.py
sed -i -E -e 's/display\.DepthMode = "Exact"( +)# Exact, Front/display.DepthMode = "Sampled"\1# Sampled, Front/' \
  ParaView/README.md
sed -i -E \
  -e 's/\{ "exact", "front", "middle", "back" \}/{ "sampled", "front", "middle", "back" }/' \
  -e 's/exact,front,middle,back/sampled,front,middle,back/g' \
  -e 's/exact\|front\|middle\|back/sampled|front|middle|back/g' \
  -e 's/must be exact, front, middle or back/must be sampled, front, middle or back/' \
  -e 's/takes exact, front, middle, back/takes sampled, front, middle, back/' \
  Examples/Cxx/sptBenchOptions.cxx Examples/Cxx/sptSceneRendering.cxx Examples/Cxx/Bench.cxx \
  Examples/Cxx/SceneRender.cxx
sed -i -E -e 's/--depth-modes exact,front/--depth-modes sampled,front/' Testing/Tools/CMakeLists.txt
sed -i -E -e 's/"DepthMode Exact"/"DepthMode Sampled"/' Testing/Cxx/TestStochasticMapperAPI.cxx
sed -i -E -e 's/Depth = "Exact"/Depth = "Sampled"/; s/\.Depth, "Exact"\)/.Depth, "Sampled")/' \
  Testing/Unit/TestBenchReport.cxx
sed -i -E -e 's/"spt depth": "Exact"/"spt depth": "Sampled"/; s/spt Exact LR 1/spt Sampled LR 1/' \
  scripts/bench-gpu-summary.py
# The bench's tables in the command-line tests' expected output: "| Exact |".
sed -i -E -e 's/spt Exact LR 1/spt Sampled LR 1/' -e 's/\| Exact \\/| Sampled \\/g' \
  Testing/Tools/CMakeLists.txt
sed -i -E -e 's/spt Exact with the camera still/spt Sampled with the camera still/' \
  -e 's/progressive spt Exact, camera still/progressive spt Sampled, camera still/' \
  -e 's/refinement of spt Exact with/refinement of spt Sampled with/' \
  Examples/Cxx/Bench.cxx Examples/Cxx/sptBenchMethods.h
sed -i -E -e 's/its cell\. Exact \(the default\) samples/its cell. Sampled (the default) samples/' \
  ParaView/Views/StochasticTetra.xml
sed -i -E -e 's/\["Exact \(the default\)", "overlap"\]/["Sampled (the default)", "overlap"]/' \
  ParaView/Testing/Python/TestPropertyPanel.py
