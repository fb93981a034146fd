#!/bin/sh
# A stand-in for nvidia-smi in the tests of scripts/bench-gpu: one GPU.
echo "NVIDIA Stand-in GPU, 0.0"
