#!/usr/bin/env bash
# Reproduces the committed light vision model and its figures: dataset -> train -> export ->
# evaluation (docs/vision.md). On this 2-core machine (2026-12-23): about 12 min of rendering,
# 45 min of training and 2 min of evaluation.
#
#   bash tools/vision/reproduce.sh            # work files under build/vision
#   WORK=/tmp/vision bash tools/vision/reproduce.sh
#
# Needs the training packages (as root: bash scripts/install_deps.sh --training) and uses
# Debian's /usr/bin/python3, which has them. Ball designs 4, 7 and 11 are held out of training
# and make the evaluation set.
set -euo pipefail
cd "$(dirname "$0")/../.."
WORK=${WORK:-build/vision}
PYTHON=/usr/bin/python3
TRAIN_DESIGNS=0-3,5,6,8-10
HELD_OUT_DESIGNS=4,7,11

bash scripts/install_deps.sh --training
cmake -S . -B build
cmake --build build -j2 --target make_dataset vision_eval
mkdir -p "$WORK"

# llvmpipe on the calling thread: the output does not depend on it
export LP_NUM_THREADS=0
build/bin/make_dataset --seed 101 --images 6000 --ball-designs "$TRAIN_DESIGNS" --out "$WORK/train"
build/bin/make_dataset --seed 103 --images 6000 --ball-designs "$TRAIN_DESIGNS" --out "$WORK/train2"
build/bin/make_dataset --seed 102 --images 400 --ball-designs "$TRAIN_DESIGNS" --out "$WORK/val"

# two stages on whole frames, each with its own one-cycle learning rate: 8 epochs from scratch on
# the first 6000 images, 8 more from there on all 12000
nice -n 10 "$PYTHON" tools/vision/train.py --train "$WORK/train" --val "$WORK/val" --size light --epochs 8 \
  --crop-height 224 --crop-width 320 --lr 3e-3 --threads 2 --seed 1 --out "$WORK/run_light"
nice -n 10 "$PYTHON" tools/vision/train.py --train "$WORK/train" "$WORK/train2" --val "$WORK/val" --size light \
  --epochs 8 --crop-height 224 --crop-width 320 --lr 1.5e-3 --threads 2 --seed 2 \
  --init-from "$WORK/run_light/checkpoint.pt" --out "$WORK/run_light2"
"$PYTHON" tools/vision/export.py --size light --checkpoint "$WORK/run_light2/checkpoint.pt" \
  --out agent/vision/models/vision_light.onnx
"$PYTHON" tools/vision/plot_history.py docs/vision_loss.png "$WORK/run_light/history.json" \
  "$WORK/run_light2/history.json"

# the thresholds in agent/vision/vision.h were chosen on seed 900 with the training designs
# (docs/vision.md); the figures come from the held-out designs
build/bin/vision_eval --seed 1000 --images 1000 --ball-designs "$HELD_OUT_DESIGNS" --out "$WORK/eval_light.json"
# ResNet18 (untrained: for its inference time only)
"$PYTHON" tools/vision/export.py --size resnet18 --out "$WORK/resnet18_untrained.onnx"
build/bin/vision_eval --seed 1000 --images 50 --ball-designs "$HELD_OUT_DESIGNS" \
  --model "$WORK/resnet18_untrained.onnx" --out "$WORK/eval_resnet18_timing.json"
echo "reproduce.sh: model agent/vision/models/vision_light.onnx, figures $WORK/eval_light.json"
