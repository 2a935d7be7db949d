"""Controllers over the glideslope family: ``lqr`` with ``schedule:``, ``dhp`` family checkpoints.

``lqr`` params ``{schedule: b737_gs_family, dt_s, a1, a2, a3}``: the LQR gain schedule of
:mod:`linear_model.lqr_schedule` over a family index (a packaged name or a path relative to
the scenario file, :mod:`linear_model.paths`). A ``dhp`` checkpoint whose metadata has
``kind: family`` builds :class:`linear_model.dhp.family.FamilyDHPController`; the files its
``metadata.json`` names are resolved from the checkpoint directory.

``design_trim: true`` flies a single-model ``dhp`` checkpoint on an aircraft file trimmed
elsewhere (e.g. ``dhp_multi_2to7``, designed on the level trim, on a glideslope
member): the states are converted to perturbations from the checkpoint's own aircraft trim
and the elevator back (:class:`linear_model.family.TrimFrame` with that one model), which
is what flying a perturbation design away from its trim needs.

Either is refused (one line) when the scenario's aircraft file is not the family's airframe
at the family's airspeed (a different JSBSim model or ``vt_fps``), unless
``allow_model_mismatch: true``; a family checkpoint is also refused when a member file has
changed since training (its sha256), whatever ``allow_model_mismatch`` says: retrain it.
"""

from __future__ import annotations

from aircraft import Aircraft
from linear_model.dhp.checkpoint import sha256_file
from linear_model.dhp.family import FamilyDHPController
from linear_model.family import FamilyModel, frame_for
from linear_model.lqr_schedule import LQRScheduleController
from linear_model.paths import resolve_path
from linear_model.validation import InputError


def _check_airframe(family: FamilyModel, aircraft: Aircraft, *, file: str, key: str,
                    allow: bool) -> None:
    if allow:
        return
    want = family.aircraft[0]
    same_model = (aircraft.jsbsim or {}).get("model") == (want.jsbsim or {}).get("model")
    if not same_model or abs(aircraft.condition.vt_fps - family.v_fps) > 1e-9:
        raise InputError(file, key, f"an aircraft file of the family's airframe "
                         f"(JSBSim {(want.jsbsim or {}).get('model')!r} at {family.v_fps:g} ft/s;"
                         " set allow_model_mismatch: true to fly it anyway)",
                         f"{aircraft.path} (JSBSim {(aircraft.jsbsim or {}).get('model')!r} "
                         f"at {aircraft.condition.vt_fps:g} ft/s)")


def load_family_model(path: str, *, file: str, key: str, base_dir=None) -> FamilyModel:
    """The family index ``path`` named under ``key`` in ``file`` (relative paths from
    ``base_dir``, default ``file``'s directory)."""
    p = resolve_path(path, kind="aircraft", file=file, key=key, base_dir=base_dir)
    if not p.is_file():
        raise InputError(file, key, "an aircraft family index file", path)
    return FamilyModel.load(p)


def build_lqr_schedule(schedule: str, dt_s: float, weights, *, aircraft: Aircraft,
                       scenario_file: str, allow: bool = False):
    key = "controller.params.schedule"
    if not isinstance(schedule, str) or not schedule:
        raise InputError(scenario_file, key, "an aircraft family index path", schedule)
    fam = load_family_model(schedule, file=scenario_file, key=key)
    _check_airframe(fam, aircraft, file=scenario_file, key=key, allow=allow)
    return LQRScheduleController(frame_for(fam, aircraft), dt_s, weights)


def build_family_dhp(meta: dict, nets: dict, *, aircraft: Aircraft, scenario_file: str,
                     allow: bool, ckpt_dir):
    key = "controller.params.checkpoint"
    for m in meta["members"]:
        p = resolve_path(m["aircraft_file"], kind="aircraft", file=scenario_file, key=key,
                         base_dir=ckpt_dir)
        if not p.is_file() or sha256_file(p) != m["aircraft_sha256"]:
            raise InputError(scenario_file, key, "a family checkpoint whose member files are "
                             f"unchanged since training (retrain: {meta['regenerate']})",
                             f"{m['aircraft_file']} changed or missing")
    fam = load_family_model(meta["family_file"], file=scenario_file, key=key, base_dir=ckpt_dir)
    _check_airframe(fam, aircraft, file=scenario_file, key=key, allow=allow)
    return FamilyDHPController(frame_for(fam, aircraft),
                               {m: e["action"] for m, e in nets.items()}, period_s=meta["dt_s"])


def build_design_trim_dhp(meta: dict, nets: dict, *, aircraft: Aircraft, scenario_file: str,
                          ckpt_dir):
    """A single-model checkpoint flown in the frame of its own design trim (module docstring)."""
    from aircraft.model import load_aircraft

    key = "controller.params.design_trim"
    p = resolve_path(meta["aircraft_file"], kind="aircraft", file=scenario_file, key=key,
                     base_dir=ckpt_dir)
    if not p.is_file() or sha256_file(p) != meta["aircraft_sha256"]:
        raise InputError(scenario_file, key, "a checkpoint whose design aircraft file is "
                         "unchanged since training", f"{meta['aircraft_file']} changed or missing")
    design = load_aircraft(p)
    fam = FamilyModel([-design.trim.gamma_deg], [design])
    _check_airframe(fam, aircraft, file=scenario_file, key=key, allow=False)
    return FamilyDHPController(frame_for(fam, aircraft),
                               {m: e["action"] for m, e in nets.items()}, period_s=meta["dt_s"],
                               with_gamma=meta["kind"] == "multi")
