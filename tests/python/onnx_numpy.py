"""A NumPy evaluator for the ONNX operators carrot's exported policy uses, as a test oracle.

Debian 12 ships no ONNX runtime (no onnxruntime, and python3-onnx 1.12 has no onnx.reference),
so the test that the ONNX file acts as carrot does runs the graph here. Only the operators and
attributes the exporter emits for the policy are covered; anything else raises.
"""
import numpy as np
from onnx import helper, numpy_helper

DTYPES = {1: np.float32, 6: np.int32, 7: np.int64, 9: np.bool_, 11: np.float64}


def _attributes(node):
    return {a.name: helper.get_attribute_value(a) for a in node.attribute}


def _conv(x, w, b, strides, pads):
    n, c, h, width = x.shape
    out_c, _, kh, kw = w.shape
    x = np.pad(x, ((0, 0), (0, 0), (pads[0], pads[2]), (pads[1], pads[3])))
    oh = (x.shape[2] - kh) // strides[0] + 1
    ow = (x.shape[3] - kw) // strides[1] + 1
    cols = np.empty((n, c, kh, kw, oh, ow), dtype=x.dtype)
    for i in range(kh):
        for j in range(kw):
            cols[:, :, i, j] = x[:, :, i:i + strides[0] * oh:strides[0], j:j + strides[1] * ow:strides[1]]
    out = np.einsum("nckluv,ockl->nouv", cols, w, optimize=True)
    return out + (0 if b is None else b.reshape(1, out_c, 1, 1))


def _max_pool(x, kernel, strides):
    n, c, h, w = x.shape
    oh, ow = (h - kernel[0]) // strides[0] + 1, (w - kernel[1]) // strides[1] + 1
    out = np.full((n, c, oh, ow), -np.inf, dtype=x.dtype)
    for i in range(kernel[0]):
        for j in range(kernel[1]):
            out = np.maximum(out, x[:, :, i:i + strides[0] * oh:strides[0], j:j + strides[1] * ow:strides[1]])
    return out


def run(model, inputs):
    values = {t.name: numpy_helper.to_array(t) for t in model.graph.initializer}
    values.update(inputs)
    for node in model.graph.node:
        a = _attributes(node)
        x = [values[name] if name else None for name in node.input]
        op = node.op_type
        if op == "Constant":
            y = numpy_helper.to_array(a["value"])
        elif op in ("Add", "Sub", "Mul", "Div"):
            y = {"Add": np.add, "Sub": np.subtract, "Mul": np.multiply, "Div": np.divide}[op](x[0], x[1])
        elif op == "Cast":
            y = x[0].astype(DTYPES[a["to"]])
        elif op == "Concat":
            y = np.concatenate(x, axis=a["axis"])
        elif op == "Conv":
            assert a.get("group", 1) == 1 and all(d == 1 for d in a.get("dilations", [1, 1]))
            y = _conv(x[0], x[1], x[2] if len(x) > 2 else None, a.get("strides", [1, 1]), a.get("pads", [0, 0, 0, 0]))
        elif op == "MaxPool":
            assert not any(a.get("pads", [0, 0, 0, 0])) and a.get("ceil_mode", 0) == 0
            y = _max_pool(x[0], a["kernel_shape"], a.get("strides", a["kernel_shape"]))
        elif op == "Relu":
            y = np.maximum(x[0], 0)
        elif op == "Tanh":
            y = np.tanh(x[0])
        elif op == "Flatten":
            axis = a.get("axis", 1)
            y = x[0].reshape(int(np.prod(x[0].shape[:axis])), -1)
        elif op == "Reshape":
            shape = [x[0].shape[i] if s == 0 else s for i, s in enumerate(x[1].tolist())]
            y = x[0].reshape(shape)
        elif op == "Gemm":
            w = x[1].T if a.get("transB", 0) else x[1]
            xa = x[0].T if a.get("transA", 0) else x[0]
            y = a.get("alpha", 1.0) * (xa @ w) + (a.get("beta", 1.0) * x[2] if len(x) > 2 else 0)
        elif op == "Gather":
            y = np.take(x[0], x[1], axis=a.get("axis", 0))
        elif op == "Slice":
            starts, ends = x[1], x[2]
            axes = x[3] if len(x) > 3 and x[3] is not None else np.arange(len(starts))
            steps = x[4] if len(x) > 4 and x[4] is not None else np.ones(len(starts), dtype=np.int64)
            index = [slice(None)] * x[0].ndim
            for s, e, ax, st in zip(starts, ends, axes, steps):
                index[int(ax)] = slice(int(s), int(min(e, np.iinfo(np.int64).max)), int(st))
            y = x[0][tuple(index)]
        elif op == "Unsqueeze":
            axes = a["axes"] if "axes" in a else x[1].tolist()
            y = x[0]
            for ax in sorted(axes):
                y = np.expand_dims(y, ax)
        else:
            raise NotImplementedError(f"ONNX operator {op} is not covered by this evaluator")
        values[node.output[0]] = np.asarray(y)
    return [values[o.name] for o in model.graph.output]
