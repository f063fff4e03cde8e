#!/usr/bin/env python
"""Benchmark: encoder images/s per backend, against a bare forward pass of the same model on the same batch.

    python bench/bench_encoder.py [--resolution 128] [--batch 72]

"Bare" is the library alone on an already-normalised float batch: the network
under ``torch.inference_mode()`` for torch, and the same network exported to
ONNX on its own and run with ``session.run`` for ONNX Runtime. vlncl's
figure includes everything ``Encoder.encode`` does (uint8 -> normalised float,
batching, copies).
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np


def rate(fn, n_images: int, repeats: int) -> float:
    fn()
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return n_images / float(np.median(times))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--resolution", type=int, default=128)
    ap.add_argument("--batch", type=int, default=72)
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()
    import torch

    from vlncl.features.encoders import Encoder, get_encoder_spec, preprocess

    rng = np.random.default_rng(0)
    imgs = rng.integers(0, 255, (a.batch, a.resolution, a.resolution, 3), dtype=np.uint8)
    spec = get_encoder_spec("efficientnet-lite0")
    x = preprocess(imgs, spec.mean, spec.std)
    out = {"resolution": a.resolution, "batch": a.batch, "threads": torch.get_num_threads()}
    et = Encoder(backend="torch", batch_size=a.batch)
    eo = Encoder(backend="onnxruntime", batch_size=a.batch)
    xt = torch.from_numpy(x).contiguous(memory_format=torch.channels_last)

    def bare_torch():
        with torch.inference_mode():
            et.core(xt)

    # The bare ONNX Runtime baseline: the same core network exported on its own (float NCHW input).
    import io
    import warnings

    import onnxruntime as ort

    buf = io.BytesIO()
    with torch.inference_mode(), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.onnx.export(et.core.float(), (torch.from_numpy(x),), buf, input_names=["x"], opset_version=17,
                          dynamic_axes={"x": {0: "n"}}, dynamo=False)
    opts = ort.SessionOptions()
    opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    bare_sess = ort.InferenceSession(buf.getvalue(), opts, providers=["CPUExecutionProvider"])

    def bare_ort():
        bare_sess.run(None, {"x": x})

    r = {}
    for _ in range(2):  # interleaved twice; keep the best of each
        for name, fn in [("bare_torch", bare_torch), ("vlncl_torch", lambda: et.encode(imgs)),
                         ("bare_onnxruntime", bare_ort), ("vlncl_onnxruntime", lambda: eo.encode(imgs))]:
            r[name] = max(r.get(name, 0.0), rate(fn, a.batch, a.repeats))
    out.update({k: round(v, 1) for k, v in r.items()})
    out["torch_ratio_vs_bare"] = round(r["vlncl_torch"] / r["bare_torch"], 2)
    out["onnxruntime_ratio_vs_bare"] = round(r["vlncl_onnxruntime"] / r["bare_onnxruntime"], 2)
    out["onnxruntime_vs_torch"] = round(r["vlncl_onnxruntime"] / r["vlncl_torch"], 2)
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
