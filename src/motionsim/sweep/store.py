"""Results on disk, chunk by chunk: nothing half-written, ever.

Beside the output ``results.parquet`` lives the parts folder
``results.parquet.parts/``: ``manifest.json`` (the sweep spec, its hash, the
chunk count) and one file per finished chunk, ``chunk-000042.parquet`` (or
``.pkl`` without pyarrow), each written to a temporary name and renamed, so a
chunk file exists whole or not at all.  ``--resume`` reads the manifest,
checks the hash and computes only the chunks without a file.  When every chunk
is there the parts are streamed into the output (again a temporary file
renamed at the end), so memory stays flat however many runs there are, and
the parts folder is removed.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pandas as pd

from ..core.errors import InputError
from ..io import atomic_write, replacing

try:  # pragma: no cover - depends on the installation
    import pyarrow  # noqa: F401
    import pyarrow.parquet as pq

    HAVE_ARROW = True
except ImportError:  # pragma: no cover
    HAVE_ARROW = False


def frame(columns: dict) -> pd.DataFrame:
    return pd.DataFrame(columns)


class PartStore:
    def __init__(self, out: str | os.PathLike):
        self.out = Path(out)
        if self.out.suffix not in (".parquet", ".csv"):
            raise InputError("--out", str(out), "a file name ending in .parquet or .csv")
        if self.out.suffix == ".parquet" and not HAVE_ARROW:
            raise InputError("--out", str(out), "a .csv file (.parquet needs pyarrow: pip install pyarrow)")
        self.parts = self.out.with_name(self.out.name + ".parts")
        self.ext = ".parquet" if HAVE_ARROW else ".pkl"

    # -- manifest ------------------------------------------------------------
    @property
    def manifest_path(self) -> Path:
        return self.parts / "manifest.json"

    def read_manifest(self) -> dict | None:
        try:
            return json.loads(self.manifest_path.read_text())
        except FileNotFoundError:
            return None

    def prepare(self, manifest: dict, resume: bool) -> set[int]:
        """Create (or check, with resume) the parts folder; return the finished chunk indices."""
        old = self.read_manifest()
        if old is not None:
            if not resume:
                raise InputError("--resume", "not given", (
                    f"--resume to continue the unfinished sweep in {self.parts} "
                    f"({len(self.done())} of {old.get('n_chunks')} chunks done), or delete that folder"))
            if old.get("hash") != manifest["hash"]:
                raise InputError("--resume", str(self.parts), (
                    f"the same sweep as the one started there (hash {old.get('hash')}, this one {manifest['hash']}): "
                    "use the same options, another --out, or delete the folder"))
            return self.done()
        self.parts.mkdir(parents=True, exist_ok=True)
        atomic_write(self.manifest_path, json.dumps(manifest, indent=1, default=repr))
        return set()

    # -- chunks --------------------------------------------------------------
    def chunk_path(self, i: int) -> Path:
        return self.parts / f"chunk-{i:06d}{self.ext}"

    def done(self) -> set[int]:
        out = set()
        if not self.parts.is_dir():
            return out
        for p in self.parts.iterdir():
            if p.name.startswith("chunk-") and p.name.endswith(self.ext):
                try:
                    out.add(int(p.name[6:12]))
                except ValueError:
                    pass
        return out

    def write_chunk(self, i: int, columns: dict):
        df = frame(columns)
        import io

        buf = io.BytesIO()
        if self.ext == ".parquet":
            df.to_parquet(buf, index=False)
        else:
            df.to_pickle(buf)
        atomic_write(self.chunk_path(i), buf.getvalue(), mode="wb", clean=False)  # (the folder goes whole)

    def read_chunk(self, i: int) -> pd.DataFrame:
        p = self.chunk_path(i)
        return pd.read_parquet(p) if self.ext == ".parquet" else pd.read_pickle(p)

    # -- the output ----------------------------------------------------------
    def assemble(self, n_chunks: int, keep_parts: bool = False) -> int:
        """Stream all chunks into the output file (atomic); return the row count."""
        missing = [i for i in range(n_chunks) if not self.chunk_path(i).exists()]
        if missing:
            raise RuntimeError(f"chunks missing: {missing[:10]}")
        rows = 0
        with replacing(self.out) as tmp:
            if self.out.suffix == ".parquet":
                rows = self._assemble_parquet(n_chunks, tmp)
            else:
                with open(tmp, "w", newline="") as fh:
                    for i in range(n_chunks):
                        df = self.read_chunk(i)
                        df.to_csv(fh, index=False, header=(i == 0))
                        rows += len(df)
                    fh.flush()
                    os.fsync(fh.fileno())
        if not keep_parts:
            shutil.rmtree(self.parts, ignore_errors=True)
        return rows

    def _assemble_parquet(self, n_chunks: int, tmp: str) -> int:
        import pyarrow as pa

        writer = None
        rows = 0
        try:
            schema = None
            for i in range(n_chunks):
                if self.ext == ".parquet":
                    table = pq.read_table(self.chunk_path(i))
                else:  # pragma: no cover
                    table = pa.Table.from_pandas(self.read_chunk(i), preserve_index=False)
                table = table.replace_schema_metadata(None)
                if schema is None:
                    schema = _widen(table.schema)
                    writer = pq.ParquetWriter(tmp, schema)
                table = _conform(table, schema)
                writer.write_table(table)
                rows += table.num_rows
        finally:
            if writer is not None:
                writer.close()
        return rows


def _widen(schema):
    """Null-typed columns (all-missing in the first chunk) become float64."""
    import pyarrow as pa

    return pa.schema([pa.field(f.name, pa.float64() if pa.types.is_null(f.type) else f.type) for f in schema])


def _conform(table, schema):
    import pyarrow as pa

    cols = []
    for f in schema:
        if f.name in table.column_names:
            col = table[f.name]
            if col.type != f.type:
                col = col.cast(f.type)
        else:
            col = pa.nulls(table.num_rows, f.type)
        cols.append(col)
    return pa.table(cols, schema=schema)
