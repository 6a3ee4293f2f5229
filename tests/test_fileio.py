"""kctool/fileio.py: atomic writes, leftover cleaning, the hardened JSON reader."""

from __future__ import annotations

import os
import stat
import time

import pytest

from kctool import fileio
from kctool.errors import InputFileError


def test_write_replaces_and_keeps_the_mode(tmp_path):
    p = tmp_path / "a.json"
    p.write_text("old", encoding="utf-8")
    os.chmod(p, 0o640)
    fileio.atomic_write_text(p, "new\n")
    assert p.read_text(encoding="utf-8") == "new\n"
    assert stat.S_IMODE(p.stat().st_mode) == 0o640
    assert [c.name for c in tmp_path.iterdir()] == ["a.json"]  # no temp file left


def test_a_new_file_gets_what_open_would_give(tmp_path):
    fileio.atomic_write_bytes(tmp_path / "n.bin", b"x")
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE((tmp_path / "n.bin").stat().st_mode) == 0o666 & ~mask


def test_a_failed_write_leaves_the_old_file_and_no_temp(tmp_path):
    p = tmp_path / "t.csv"
    p.write_text("old", encoding="utf-8")
    with pytest.raises(RuntimeError):
        with fileio.atomic_open(p, "w", encoding="utf-8") as f:
            f.write("half")
            raise RuntimeError("disk full")
    assert p.read_text(encoding="utf-8") == "old"
    assert [c.name for c in tmp_path.iterdir()] == ["t.csv"]


def test_text_encoding_and_newlines(tmp_path):
    p = tmp_path / "x.csv"
    fileio.atomic_write_text(p, "a,b\r\n", encoding="utf-8-sig", newline="")
    assert p.read_bytes() == b"\xef\xbb\xbfa,b\r\n"


def test_replace_is_retried_while_windows_holds_the_file(tmp_path, monkeypatch):
    calls = []
    real = os.replace

    def flaky(src, dst):
        calls.append(dst)
        if len(calls) < 3:
            raise PermissionError(13, "being used by another process")
        real(src, dst)

    monkeypatch.setattr(fileio.os, "replace", flaky)
    monkeypatch.setattr(fileio, "_WINDOWS", True)
    monkeypatch.setattr(fileio.time, "sleep", lambda s: None)
    fileio.atomic_write_text(tmp_path / "w.json", "{}")
    assert len(calls) == 3 and (tmp_path / "w.json").read_text() == "{}"


def test_replace_gives_up_after_a_while(tmp_path, monkeypatch):
    def always(src, dst):
        raise PermissionError(13, "being used by another process")

    monkeypatch.setattr(fileio.os, "replace", always)
    monkeypatch.setattr(fileio, "_WINDOWS", True)
    monkeypatch.setattr(fileio.time, "sleep", lambda s: None)
    with pytest.raises(PermissionError):
        fileio.atomic_write_text(tmp_path / "w.json", "{}")
    assert list(tmp_path.iterdir()) == []


def test_clean_leftovers_removes_only_old_temp_files_of_ours(tmp_path):
    old = time.time() - 3600
    ours = tmp_path / ".a.json.1234abcd.kctool-tmp"
    fresh = tmp_path / ".b.json.99999999.kctool-tmp"
    sub = tmp_path / "folder" / ".c.json.00000000.kctool-tmp"
    theirs = tmp_path / ".notes.tmp"
    sub.parent.mkdir()
    for p in (ours, fresh, sub, theirs):
        p.write_text("x")
    for p in (ours, sub, theirs):
        os.utime(p, (old, old))
    removed = fileio.clean_leftovers(tmp_path)
    assert set(removed) == {ours, sub}
    assert fresh.exists() and theirs.exists()
    assert fileio.clean_leftovers(tmp_path / "missing") == []


@pytest.mark.parametrize("data, says", [
    (b"", "empty"),
    (b"{", "not JSON"),
    (b"[" * 5000 + b"]" * 5000, "deeper"),
    (b"[" * 200_000, "deeper"),  # the decoder recurses before it sees the end
    (b'{"a": ' + b"1" * 6000 + b"}", "thousands of digits"),
    (b"\xff\xfe\xfa", "not UTF-16-LE"),
    (b'\xff\xfe{\x00}\x00\x00\xd8', "not UTF-16-LE text (byte 6 is 0x00)"),  # offset in the file, its BOM counted
    (b"caf\xe9", "not UTF-8"),
])
def test_read_json_refuses_with_a_sentence(tmp_path, data, says):
    p = tmp_path / "f.json"
    p.write_bytes(data)
    with pytest.raises(InputFileError) as e:
        fileio.read_json(p)
    assert says in str(e.value) and str(p) in str(e.value)


def test_read_json_honours_byte_order_marks(tmp_path):
    p = tmp_path / "f.json"
    for data in (b'\xef\xbb\xbf{"a": 1}', "\ufeff{\"a\": 1}".encode("utf-16-le"), b'{"a": 1}'):
        p.write_bytes(data)
        assert fileio.read_json(p) == {"a": 1}


def test_read_json_refuses_a_file_too_big_before_reading_it(tmp_path):
    p = tmp_path / "big.json"
    p.write_bytes(b" " * 2048 + b"{}")
    with pytest.raises(InputFileError, match="larger than"):
        fileio.read_json(p, max_bytes=1024)
