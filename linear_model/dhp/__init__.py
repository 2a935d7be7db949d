"""Dual heuristic programming (DHP) adaptive critic of Saini & Balakrishnan 1997, in torch.

Modules: :mod:`.networks` (action and critic MLPs), :mod:`.problems` (the scaled
error-coordinate LQ problems the networks are trained on, glideslope and flare),
:mod:`.trainer` (eq. 3.8/3.9 cycles), :mod:`.config` (strict YAML), :mod:`.checkpoint`
(safetensors + JSON) and :mod:`.controller` (the ``dhp`` Controller).
"""
