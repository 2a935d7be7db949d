"""A campaign folder's run records: a journal of the open chunk and sealed Parquet shards.

Layout of ``DIR/records``::

    journal.jsonl         the open chunk: one JSON line per finished run, appended and flushed
                          by the one writer (the campaign process) as each run finishes
    chunk-000000.parquet  a sealed chunk of :data:`CHUNK_RUNS` records, written to a temporary
    chunk-000001.parquet  file, fsynced and renamed into place, then the journal is emptied

A shard holds one row per run: ``run_id``, ``index``, ``controller``, ``plant``,
``scenario_hash``, ``outcome`` (for readers that want a column without the records) and
``record``, the run's record as the JSON text the journal held, so a record reads back
exactly as it was written whichever file it is in.

What a kill at any instant leaves is readable without loss or duplication: a line torn by the
kill is not a record (:meth:`Store.records` skips it and the next writer cuts it off), a run
sealed into a shard but still in the journal (killed between the rename and the emptying) is
read once (records are deduplicated by ``run_id``, and the next writer drops the journal's
copy), and a shard is either complete or absent (the rename). Of two records of one run the
later one holds (a stale record, of a scenario the campaign no longer plans, is flown again
and superseded). A restarted campaign reads the records and flies only the runs that have
none.

:meth:`Store.records` is the one way to read a folder's records (the campaign's summary, the
envelope's statistics, ``rerun``, scripts and tests).
"""

from __future__ import annotations

import json
import os
from json.encoder import c_make_encoder, encode_basestring_ascii
from pathlib import Path
from typing import Any, Callable, Iterator

from linear_model.atomic import write_atomic
from linear_model.validation import InputError

#: Records per sealed shard (a JSBSim record is about 4 KB of JSON, a linear one 3 KB).
CHUNK_RUNS = 1000
#: Test hook: records per shard instead of :data:`CHUNK_RUNS` (to seal within a small test).
CHUNK_ENV = "AUTOLAND_RECORDS_CHUNK_RUNS"
JOURNAL = "journal.jsonl"
_COLUMNS = ("run_id", "index", "controller", "plant", "scenario_hash", "outcome")


def _columns(rec: dict) -> tuple:
    """A record's values of the shard's own columns (:data:`_COLUMNS`)."""
    return tuple(rec.get(c) for c in _COLUMNS)


def compact_json(default: Callable[[Any], Any] | None = None) -> Callable[[Any], str]:
    """``json.JSONEncoder(sort_keys=True, separators=(",", ":"), default=default).encode``
    of a mapping: the C encoder that method makes on each call, made once (its set-up was a
    third of the time of encoding a run's wind section, measured). Without the check for
    circular references, which records and scenarios do not have (a mapping that did would
    end in RecursionError)."""
    if c_make_encoder is None:  # an interpreter without the C accelerator: the library's
        return json.JSONEncoder(sort_keys=True, separators=(",", ":"), default=default).encode
    enc = c_make_encoder(None, default, encode_basestring_ascii, None, ":", ",", True, False,
                         True)
    return lambda obj: "".join(enc(obj, 0))


#: The one encoder of record text (what ``json.dumps(obj, sort_keys=True,
#: separators=(",", ":"), default=float)`` makes).
_dumps = compact_json(default=float)


def record_text(rec: dict, scenario_text: str | None = None) -> str:
    """The JSON text a record is kept as: sorted keys, no spaces, NumPy numbers as floats.

    With ``scenario_text`` (``rec["scenario"]`` in that form, which a campaign already made
    for the scenario hash) the text is put together from the items before ``"scenario"``,
    that text and the items after it: the text :func:`json.dumps` gives, a top-level item at
    a time in key order."""
    if scenario_text is None or "scenario" not in rec:
        return _dumps(rec)
    lo = _dumps({k: v for k, v in rec.items() if k < "scenario"})[1:-1]
    hi = _dumps({k: v for k, v in rec.items() if k > "scenario"})[1:-1]
    return ("{" + lo + ("," if lo else "") + '"scenario":' + scenario_text
            + ("," if hi else "") + hi + "}")


def _shard_name(i: int) -> str:
    return f"chunk-{i:06d}.parquet"


class Store:
    """The run records of the campaign folder ``out_dir`` (see module docstring).

    Parameters
    ----------
    out_dir : Path
        The campaign folder; ``records/`` is made in it.
    chunk_runs : int or None
        Records per sealed shard (default :data:`CHUNK_RUNS`).
    """

    def __init__(self, out_dir: Path, *, chunk_runs: int | None = None):
        self.dir = Path(out_dir)
        self.records_dir = self.dir / "records"
        self.chunk_runs = int(chunk_runs or os.environ.get(CHUNK_ENV) or CHUNK_RUNS)
        self._journal = None  # the open journal file of the writer
        # the journal's records as (JSON text, shard columns), kept by the writer
        self._open: list[tuple[str, tuple]] = []

    # ------------------------------------------------------------ reading
    def shards(self) -> list[Path]:
        """The sealed shards, in the order they were written."""
        return sorted(self.records_dir.glob("chunk-*.parquet"))

    def _journal_lines(self) -> tuple[list[str], int]:
        """The journal's complete records (JSON text) and the byte length they take."""
        try:
            data = (self.records_dir / JOURNAL).read_bytes()
        except FileNotFoundError:
            return [], 0
        lines, good, pos = [], 0, 0
        while pos < len(data):
            end = data.find(b"\n", pos)
            if end < 0:
                break  # torn tail: the kill came mid-line
            line = data[pos:end].decode("utf-8", errors="replace")
            try:
                json.loads(line)
            except json.JSONDecodeError:
                break  # a torn line cannot be followed by a good one (one writer, appends)
            lines.append(line)
            pos = good = end + 1
        return lines, good

    def _texts(self) -> Iterator[tuple[str, str]]:
        """``(run_id, record JSON)`` of every record, shards first, maybe repeated."""
        for shard in self.shards():
            import pyarrow.parquet as pq

            t = pq.read_table(shard, columns=["run_id", "record"])
            yield from zip(t.column("run_id").to_pylist(), t.column("record").to_pylist())
        for line in self._journal_lines()[0]:
            yield json.loads(line)["run_id"], line

    def _sources(self) -> Iterator[tuple[list[str], Callable[[], list[str]]]]:
        """Per shard, then the journal: its run ids and a function reading its records'
        JSON texts."""
        import pyarrow.parquet as pq

        for shard in self.shards():
            ids = pq.read_table(shard, columns=["run_id"]).column("run_id").to_pylist()
            yield ids, (lambda s=shard: pq.read_table(s, columns=["record"])
                        .column("record").to_pylist())
        lines = self._journal_lines()[0]
        yield [json.loads(x)["run_id"] for x in lines], (lambda: lines)

    def index(self) -> dict[str, str]:
        """Every run's scenario hash (of its last record), read from the shards' columns
        and the journal without reading the records (what a resumed campaign compares its
        plan with)."""
        import pyarrow.parquet as pq

        out: dict[str, str] = {}
        for shard in self.shards():
            t = pq.read_table(shard, columns=["run_id", "scenario_hash"])
            out.update(zip(t.column("run_id").to_pylist(),
                           t.column("scenario_hash").to_pylist()))
        for line in self._journal_lines()[0]:
            rec = json.loads(line)
            out[rec["run_id"]] = rec.get("scenario_hash")
        return out

    def iter_records(self, run_ids: set[str] | None = None) -> Iterator[dict]:
        """The last record of every run (of those in ``run_ids``), one source at a time
        (in the order they were written, not by ``run_id``): a folder of any size is read
        in the memory of one shard."""
        last: dict[str, tuple[int, int]] = {}
        for src, (ids, _) in enumerate(self._sources()):
            for row, rid in enumerate(ids):
                if run_ids is None or rid in run_ids:
                    last[rid] = (src, row)
        for src, (ids, texts) in enumerate(self._sources()):
            if not any(last.get(rid, (None,))[0] == src for rid in ids):
                continue
            for row, (rid, text) in enumerate(zip(ids, texts())):
                if last.get(rid) == (src, row):
                    yield json.loads(text)

    def records(self) -> list[dict]:
        """Every run's record once (its last), in ``run_id`` order."""
        seen: dict[str, str] = {}
        for run_id, text in self._texts():
            seen[run_id] = text
        return [json.loads(seen[k]) for k in sorted(seen)]

    def _sealed_ids(self) -> set[str]:
        import pyarrow.parquet as pq

        return {i for s in self.shards()
                for i in pq.read_table(s, columns=["run_id"]).column("run_id").to_pylist()}

    def load(self, run_id: str) -> dict | None:
        """The record of ``run_id`` (its last), or None."""
        found = None
        for rid, text in self._texts():
            if rid == run_id:
                found = text
        return None if found is None else json.loads(found)

    # ------------------------------------------------------------ the campaign's claim
    def claim(self, meta: dict, *, file_hash: str) -> None:
        """Write ``campaign.json`` (``meta``), or refuse a folder holding another campaign
        (a different ``hash``)."""
        path = self.dir / "campaign.json"
        self.dir.mkdir(parents=True, exist_ok=True)
        if path.is_file():
            try:
                old = json.loads(path.read_text())
            except (OSError, json.JSONDecodeError):
                old = None
            if old is not None and old.get("hash") != file_hash:
                raise InputError(str(path), "hash", f"{file_hash[:12]}... (this campaign); "
                                 "use another --out to start a different campaign",
                                 str(old.get("hash"))[:12] + "...")
        write_atomic(path, json.dumps(meta, indent=2) + "\n")

    # ------------------------------------------------------------ writing (one writer)
    def open(self) -> None:
        """Start writing: cut a torn journal tail off (so appends start on a line), drop the
        journal's records that a shard already holds, seal a journal that is a full chunk."""
        self.records_dir.mkdir(parents=True, exist_ok=True)
        path = self.records_dir / JOURNAL
        lines, good = self._journal_lines()
        sealed = self._sealed_ids() if lines else set()
        keep = [x for x in lines if json.loads(x)["run_id"] not in sealed]
        if len(keep) < len(lines):  # killed between a seal's rename and the emptying
            write_atomic(path, "".join(x + "\n" for x in keep))
            lines = keep
        elif path.exists() and path.stat().st_size != good:
            with open(path, "r+b") as f:
                f.truncate(good)
        self._journal = open(path, "ab")
        self._open = [(x, _columns(json.loads(x))) for x in lines]
        if len(self._open) >= self.chunk_runs:
            self.seal()

    def write(self, rec: dict, *, scenario_text: str | None = None) -> None:
        """Append ``rec`` (JSON-serialisable; NumPy numbers as floats). It reads back as the
        JSON it was written as (:meth:`records`). ``scenario_text``: ``rec["scenario"]`` as
        canonical JSON (sorted keys, no spaces), when the caller has it (the record's text
        is then put together around it instead of encoding the scenario again)."""
        if not isinstance(rec.get("run_id"), str):
            raise ValueError(f"a run record needs its run_id, got {rec.get('run_id')!r}")
        if self._journal is None:
            self.open()
        text = record_text(rec, scenario_text)
        self._journal.write(text.encode("utf-8") + b"\n")
        self._journal.flush()  # in the kernel's hands: a killed process loses nothing
        self._open.append((text, _columns(rec)))
        if len(self._open) >= self.chunk_runs:
            self.seal()

    def seal(self) -> None:
        """Write the journal's records as the next shard (atomically), then empty it."""
        rows = (self._open if self._journal is not None else
                [(x, _columns(json.loads(x))) for x in self._journal_lines()[0]])
        if rows:
            import pyarrow as pa
            import pyarrow.parquet as pq

            cols = list(zip(*(c for _, c in rows)))
            table = pa.table({**{c: pa.array(v, type=pa.int64() if c == "index"
                                             else pa.string()) for c, v in zip(_COLUMNS, cols)},
                              "record": pa.array([t for t, _ in rows], type=pa.string())})
            shards = self.shards()
            nxt = int(shards[-1].stem.split("-")[1]) + 1 if shards else 0
            def write(tmp: str) -> None:  # on disk before the rename makes it the shard
                pq.write_table(table, tmp)
                fd = os.open(tmp, os.O_RDONLY)
                try:
                    os.fsync(fd)
                finally:
                    os.close(fd)

            write_atomic(self.records_dir / _shard_name(nxt), write)
        if self._journal is not None:
            self._journal.close()
        path = self.records_dir / JOURNAL
        with open(path, "wb") as f:  # emptied only once the shard is in place
            os.fsync(f.fileno())
        self._journal = open(path, "ab")
        self._open = []

    def close(self) -> None:
        """Seal what the journal holds and stop writing."""
        if self._journal is not None:
            self.seal()
            self._journal.close()
            self._journal = None
