"""Loss curves of one or more consecutive training stages (train.py's history.json) as a PNG.

  /usr/bin/python3 tools/vision/plot_history.py OUT.png HISTORY.json [HISTORY2.json ...]
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    out, files = argv[0], argv[1:]
    epochs, stage_starts, histories = [], [], []
    for file in files:
        with open(file) as f:
            history = json.load(f)
        histories.append(history)
        stage_starts.append(len(epochs) + 1)
        epochs.extend(history["epochs"])
    x = list(range(1, len(epochs) + 1))
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.4))
    for ax, key, title in zip(axes, ("total", "heatmap", "segment"),
                              ("total loss", "heatmap (weighted MSE)", "segmentation (cross-entropy)")):
        ax.plot(x, [e["train"][key] for e in epochs], "o-", label="train (augmented)")
        ax.plot(x, [e["val"][key] for e in epochs], "s-", label="validation (whole frames)")
        for start in stage_starts[1:]:
            ax.axvline(start - 0.5, color="grey", linestyle=":")
        ax.set_title(title)
        ax.set_xlabel("epoch")
        ax.set_yscale("log")
        ax.grid(True, alpha=0.3)
    axes[0].legend()
    args = histories[0]["args"]
    fig.suptitle(f"vision network ({args['size']}): total = {args['weight_heatmap']:g} x heatmap + "
                 f"{args['weight_segment']:g} x segmentation" + (" (dotted: next stage)" if len(files) > 1 else ""))
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1:])
