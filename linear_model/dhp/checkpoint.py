"""DHP checkpoints: ``model.safetensors`` (tensors) + ``metadata.json`` in one directory.

Tensor names: ``<mode>.action.<param>``, ``<mode>.critic.<param>`` and
``<mode>.critic_out_scale`` for ``mode`` in ``glideslope``, ``flare``. The JSON holds the
network specs needed to rebuild the modules, the aircraft file path and sha256, the
derivatives, trim point, sample time, utility weights, state scaling, seed, training time,
the per-cycle history and final errors, the torch version and the regenerate command. Both
files are written to temporaries and moved into place with ``os.replace``. Loading uses
:func:`safetensors.torch.load_file` only (no pickle).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import torch
from safetensors.torch import load_file, save_file

from ..atomic import write_atomic
from .networks import MLP, build

TENSORS, META = "model.safetensors", "metadata.json"


def sha256_file(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def save(out_dir, nets: dict[str, tuple[MLP, MLP, torch.Tensor]], metadata: dict) -> Path:
    """Write ``{mode: (action, critic, critic_out_scale)}`` and ``metadata`` atomically."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    tensors, specs = {}, {}
    for mode, (action, critic, scale) in nets.items():
        for name, net in (("action", action), ("critic", critic)):
            for k, v in net.state_dict().items():
                tensors[f"{mode}.{name}.{k}"] = v.detach().contiguous().clone()
        tensors[f"{mode}.critic_out_scale"] = torch.as_tensor(scale, dtype=torch.float32)
        specs[mode] = {"action": action.spec(), "critic": critic.spec()}
    meta = dict(metadata, networks=specs, format="autoland-dhp-1")
    write_atomic(out / TENSORS, lambda p: save_file(tensors, p))
    write_atomic(out / META, json.dumps(meta, indent=1, default=float))
    return out


def load(ckpt_dir) -> tuple[dict, dict[str, dict]]:
    """Return ``(metadata, {mode: {"action": MLP, "critic": MLP, "out_scale": Tensor}})``."""
    d = Path(ckpt_dir)
    meta = json.loads((d / META).read_text())
    tensors = load_file(str(d / TENSORS))
    nets = {}
    for mode, spec in meta["networks"].items():
        entry = {}
        for name in ("action", "critic"):
            net = build(spec[name])
            prefix = f"{mode}.{name}."
            net.load_state_dict({k[len(prefix):]: v for k, v in tensors.items()
                                 if k.startswith(prefix)})
            net.eval()
            entry[name] = net
        entry["out_scale"] = tensors[f"{mode}.critic_out_scale"]
        nets[mode] = entry
    return meta, nets
