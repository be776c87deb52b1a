"""Trains the vision network on make_dataset output.

  /usr/bin/python3 tools/vision/train.py --train DIR --val DIR --size light --epochs E --out DIR

Loss: weight_heatmap * weighted MSE of the heatmaps + weight_segment * cross-entropy of the
segmentation. The heatmap MSE weighs each cell by 1 + peak_weight * target, so that the few cells
near objects are not drowned by the empty ones. Augmentation: horizontal flip, brightness,
contrast and saturation, ball-design substitution (the ball repainted with another training
image's design or a random synthetic one, keeping its shading), and optionally random crops:
the network is fully convolutional, and a crop of CROP_H x CROP_W (a multiple of 32, at 4-pixel
offsets so that targets stay cell-aligned) trains faster per image than the whole frame (about
2.7 x for 128 x 160 on the 2-core machine of 2026-12-23); half of the crops are placed over the
ball when there is one. tools/vision/reproduce.sh trains on
whole frames (--crop-height 224 --crop-width 320), which keep a near robot and the background
above the field in view.

Writes OUT/checkpoint.pt (last epoch), OUT/history.json (losses per epoch) and OUT/train.log.
With --init-from CKPT a run continues from another run's weights with its own learning-rate
cycle (tools/vision/reproduce.sh trains in two such stages).
Deterministic for the same data, arguments and thread count (seeded generators only).
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import torch
import torch.nn.functional as F

import data
from model import VisionNet, parameter_count


def crop_origin(ds, index, rng, args):
    """Top-left corner (row, col) of the crop in network pixels, a multiple of 4: over the ball for
    half of the crops when there is one, else anywhere."""
    rows, cols = (data.NET_H - args.crop_height) // 4, (data.NET_W - args.crop_width) // 4
    targets = [p for p in ds.points[index] if p[0] == 0] if rng.random() < 0.5 else []
    if targets:
        _, x, y, _ = targets[rng.integers(len(targets))]
        # the target's cell lies inside the crop, at least two cells from its edge where possible
        col = int(np.clip(x - 2 - rng.integers(0, max(1, args.crop_width // 4 - 4)), 0, cols))
        row = int(np.clip(y - 2 - rng.integers(0, max(1, args.crop_height // 4 - 4)), 0, rows))
    else:
        row, col = int(rng.integers(0, rows + 1)), int(rng.integers(0, cols + 1))
    return row * 4, col * 4


def augment(ds, index, rng, args):
    image = ds.images[index].copy()
    ball = ds.balls[index]
    if ball is not None and rng.random() < args.substitute_p:
        source = None
        if rng.random() < 0.4 and ds.with_ball:
            j = ds.with_ball[rng.integers(len(ds.with_ball))]
            r0, c0, mask = ds.balls[j]
            source = (ds.images[j][r0:r0 + mask.shape[0], c0:c0 + mask.shape[1]], mask)
        data.substitute_ball(image, ball, rng, source)
    x = image.astype(np.float32) / 255.0
    gain = rng.uniform(0.7, 1.3)
    contrast = rng.uniform(0.8, 1.2)
    saturation = rng.uniform(0.7, 1.3)
    grey = x.mean(axis=2, keepdims=True)
    x = grey + (x - grey) * saturation
    x = (x - 0.5) * contrast + 0.5
    x = np.clip(x * gain, 0.0, 1.0)
    flip = rng.random() < 0.5
    segment = ds.segments[index]
    if flip:
        x = x[:, ::-1]
        segment = segment[:, ::-1]
    heat = data.render_heatmaps(ds.points[index], flip)
    r0, c0 = crop_origin(ds, index, rng, args)
    if flip:
        c0 = data.NET_W - args.crop_width - c0
    x = x[r0:r0 + args.crop_height, c0:c0 + args.crop_width]
    segment = segment[r0 // 4:(r0 + args.crop_height) // 4, c0 // 4:(c0 + args.crop_width) // 4]
    heat = heat[:, r0 // 4:(r0 + args.crop_height) // 4, c0 // 4:(c0 + args.crop_width) // 4]
    return x.transpose(2, 0, 1), heat, segment


def batch(ds, indices, rng, args):
    xs, hs, ss = zip(*(augment(ds, i, rng, args) for i in indices))
    return (torch.from_numpy(np.ascontiguousarray(np.stack(xs))), torch.from_numpy(np.stack(hs)),
            torch.from_numpy(np.ascontiguousarray(np.stack(ss))))


def losses(net, x, heat, segment, args):
    pred_heat, pred_segment = net(x)
    weight = 1.0 + args.peak_weight * heat
    heat_loss = (weight * (pred_heat - heat) ** 2).mean()
    class_weight = torch.tensor(args.class_weights, dtype=torch.float32)
    segment_loss = F.cross_entropy(pred_segment, segment, weight=class_weight)
    total = args.weight_heatmap * heat_loss + args.weight_segment * segment_loss
    return total, heat_loss, segment_loss


def evaluate(net, ds, args):
    net.eval()
    sums = np.zeros(3)
    n = 0
    with torch.no_grad():
        for start in range(0, len(ds), args.batch):
            idx = list(range(start, min(start + args.batch, len(ds))))
            x = torch.from_numpy(ds.images[idx].astype(np.float32).transpose(0, 3, 1, 2) / 255.0)
            heat = torch.from_numpy(np.stack([data.render_heatmaps(ds.points[i]) for i in idx]))
            segment = torch.from_numpy(ds.segments[idx])
            t, h, s = losses(net, x, heat, segment, args)
            sums += np.array([t.item(), h.item(), s.item()]) * len(idx)
            n += len(idx)
    net.train()
    return (sums / n).tolist()


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--train", required=True, nargs="+", help="one or more make_dataset directories")
    parser.add_argument("--val", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--size", default="light", choices=["light", "resnet18"])
    parser.add_argument("--epochs", type=int, default=8)
    parser.add_argument("--batch", type=int, default=16)
    parser.add_argument("--lr", type=float, default=3e-3)
    parser.add_argument("--weight-decay", type=float, default=1e-4)
    parser.add_argument("--weight-heatmap", type=float, default=100.0)
    parser.add_argument("--weight-segment", type=float, default=1.0)
    parser.add_argument("--peak-weight", type=float, default=20.0)
    parser.add_argument("--class-weights", type=float, nargs=3, default=[1.0, 1.0, 2.0])
    parser.add_argument("--substitute-p", type=float, default=0.6)
    parser.add_argument("--crop-height", type=int, default=128)
    parser.add_argument("--crop-width", type=int, default=160)
    parser.add_argument("--limit", type=int, help="use only the first N training images")
    parser.add_argument("--val-limit", type=int, default=200, help="use only the first N validation images")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--init-from", help="start from this checkpoint's weights (a second stage), not from random ones")
    args = parser.parse_args(argv)
    if args.crop_height % 32 or args.crop_width % 32:
        parser.error("--crop-height and --crop-width must be multiples of 32")

    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    os.makedirs(args.out, exist_ok=True)
    log = open(os.path.join(args.out, "train.log"), "a")

    def say(text):
        print(text, flush=True)
        log.write(text + "\n")
        log.flush()

    start = time.time()
    train = data.Dataset(args.train, args.limit)
    val = data.Dataset(args.val, args.val_limit)
    say(f"train: {len(train)} images, val: {len(val)} images, loaded in {time.time() - start:.0f} s")

    net = VisionNet(args.size)
    if args.init_from:
        net.load_state_dict(torch.load(args.init_from, map_location="cpu")["model"])
        say(f"train: weights from {args.init_from}")
    say(f"train: {args.size}, {parameter_count(net)} parameters, {json.dumps(vars(args))}")
    optimiser = torch.optim.AdamW(net.parameters(), lr=args.lr, weight_decay=args.weight_decay)
    steps_per_epoch = len(train) // args.batch
    schedule = torch.optim.lr_scheduler.OneCycleLR(optimiser, max_lr=args.lr, total_steps=args.epochs * steps_per_epoch,
                                                   pct_start=0.1)
    history = {"args": vars(args), "epochs": []}
    for epoch in range(args.epochs):
        order = rng.permutation(len(train))
        sums = np.zeros(3)
        epoch_start = time.time()
        for step in range(steps_per_epoch):
            x, heat, segment = batch(train, order[step * args.batch:(step + 1) * args.batch], rng, args)
            total, h, s = losses(net, x, heat, segment, args)
            optimiser.zero_grad()
            total.backward()
            optimiser.step()
            schedule.step()
            sums += [total.item(), h.item(), s.item()]
            if step % 100 == 99:
                mean = sums / (step + 1)
                say(f"epoch {epoch + 1} step {step + 1}/{steps_per_epoch}: loss {mean[0]:.4f} "
                    f"(heatmap {mean[1]:.5f}, segment {mean[2]:.4f}), {(time.time() - epoch_start) / (step + 1) * 1000:.0f} ms/step")
        train_mean = (sums / steps_per_epoch).tolist()
        val_losses = evaluate(net, val, args)
        history["epochs"].append({"epoch": epoch + 1, "train": dict(zip(("total", "heatmap", "segment"), train_mean)),
                                  "val": dict(zip(("total", "heatmap", "segment"), val_losses)),
                                  "seconds": time.time() - epoch_start})
        say(f"epoch {epoch + 1}: train {train_mean[0]:.4f} val {val_losses[0]:.4f} "
            f"(val heatmap {val_losses[1]:.5f}, segment {val_losses[2]:.4f}), {time.time() - epoch_start:.0f} s")
        torch.save({"model": net.state_dict(), "size": args.size, "epoch": epoch + 1},
                   os.path.join(args.out, "checkpoint.pt"))
        with open(os.path.join(args.out, "history.json"), "w") as f:
            json.dump(history, f, indent=1)
    say(f"train: done in {(time.time() - start) / 60:.1f} min")


if __name__ == "__main__":
    main(sys.argv[1:])
