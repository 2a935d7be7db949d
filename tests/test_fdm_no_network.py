"""Loading the 737 through harness.jsbsim.fdm opens no network socket (the stock model would)."""

import os
import socket
from pathlib import Path

import pytest

from harness.jsbsim import fdm as fdmlib
TCP_LISTEN = "0A"


def _socket_inodes() -> set[str]:
    inodes = set()
    for fd in os.listdir("/proc/self/fd"):
        try:
            target = os.readlink(f"/proc/self/fd/{fd}")
        except OSError:
            continue
        if target.startswith("socket:["):
            inodes.add(target[8:-1])
    return inodes


def _bound_ports() -> list[tuple[str, int]]:
    """(proto, local port) of this process's listening TCP and bound UDP sockets."""
    mine = _socket_inodes()
    found = []
    for proto in ("tcp", "tcp6", "udp", "udp6"):
        p = Path(f"/proc/net/{proto}")
        if not p.exists():
            continue
        for line in p.read_text().splitlines()[1:]:
            cols = line.split()
            local, state, inode = cols[1], cols[3], cols[9]
            if inode not in mine:
                continue
            if proto.startswith("tcp") and state != TCP_LISTEN:
                continue
            found.append((proto, int(local.rsplit(":", 1)[1], 16)))
    return found


def test_detector_sees_a_listening_socket():
    # Positive control: the check below would catch a bound socket.
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.bind(("127.0.0.1", 0))
    s.listen()
    try:
        assert ("tcp", s.getsockname()[1]) in _bound_ports()
    finally:
        s.close()


def test_stock_737_has_io_blocks_and_copy_has_none():
    assert fdmlib.stock_io_blocks("737") >= 2  # telnet TCP 5137 and UDP 5139
    root = fdmlib.sanitized_root("737")
    import jsbsim
    assert Path(jsbsim.get_default_root_dir()).resolve() not in root.resolve().parents
    text = (root / "aircraft" / "737" / "737.xml").read_text()
    assert "port=" not in text


def test_loaded_and_flown_737_binds_no_port():
    before = set(_bound_ports())
    f = fdmlib.make_fdm("737")
    f["ic/h-agl-ft"] = 300.0
    f["ic/vt-fps"] = 235.6
    f.run_ic()
    for _ in range(240):
        f.run()
    new = set(_bound_ports()) - before
    assert not new, f"JSBSim opened {new}"
    assert f["position/h-agl-ft"] > 0  # it really flew


@pytest.mark.parametrize("model", ["737"])
def test_sanitized_root_built_once(model):
    assert fdmlib.sanitized_root(model) is fdmlib.sanitized_root(model)
