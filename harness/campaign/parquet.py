"""Campaign tables as Parquet (pyarrow), beside the CSV, for pandas/polars users.

The same rows and columns as ``summary.csv`` (:func:`harness.campaign.stats.summary_columns`)
with types instead of text: ``index`` and ``gust_seed`` int64, ``pass_*`` bool, the text
columns string, every other column float64; a missing value (no touchdown, a dispersion not
drawn) is null. Written atomically.
"""

from __future__ import annotations

from pathlib import Path

from linear_model.atomic import write_atomic

_INT = ("index", "gust_seed")
_TEXT = ("run_id", "controller", "plant", "outcome", "reason")


def column_type(name: str):
    import pyarrow as pa

    if name in _INT:
        return pa.int64()
    if name in _TEXT:
        return pa.string()
    if name.startswith("pass_"):
        return pa.bool_()
    return pa.float64()


def write_parquet(path: str | Path, rows: list[dict], columns: list[str]) -> Path:
    """Write ``rows`` (dicts keyed by ``columns``) as one Parquet table at ``path``."""
    return write_parquet_columns(path, {c: [r.get(c) for r in rows] for c in columns})


def write_parquet_columns(path: str | Path, columns) -> Path:
    """Write ``columns`` (a mapping, or pairs, of name and the values of every row, in
    order; taken one at a time, so a list of values may be made as it is asked for) as one
    Parquet table at ``path``, each column typed by :func:`column_type`."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    names, arrays = [], []
    for c, v in (columns.items() if isinstance(columns, dict) else columns):
        names.append(c)
        arrays.append(pa.array(v, type=column_type(c)))
        del v
    schema = pa.schema([(c, column_type(c)) for c in names])
    table = pa.table(dict(zip(names, arrays)), schema=schema)
    return write_atomic(path, lambda tmp: pq.write_table(table, tmp))


def write_parquet_blocks(path: str | Path, columns: list[str], blocks) -> Path:
    """Write the row blocks ``blocks`` (each a mapping of every name in ``columns`` to that
    block's values) as one Parquet table at ``path``, a row group a block: a table of any
    length is written in the memory of one block. The same rows and types as
    :func:`write_parquet_columns` of the blocks put together."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    schema = pa.schema([(c, column_type(c)) for c in columns])

    def write(tmp: str) -> None:
        with pq.ParquetWriter(tmp, schema) as w:
            for block in blocks:
                w.write_table(pa.table({c: pa.array(block[c], type=schema.field(c).type)
                                        for c in columns}, schema=schema))

    return write_atomic(path, write)
