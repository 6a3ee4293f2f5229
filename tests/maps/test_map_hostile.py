"""Hostile and broken files: each is refused with a clear one-line MapFileError, quickly,
and nothing outside the file is read or fetched."""

from __future__ import annotations

import socket
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from maptexts import map_xml, point_xml
from kctool.cli import main
from kctool.maps import MapFileError, load_map, parse_map

SECRET = "TOP-SECRET-7f3a"


class _Listener:
    """A TCP socket on 127.0.0.1 that counts connection attempts (it never answers)."""

    def __init__(self) -> None:
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(8)
        self.sock.settimeout(0.2)
        self.port = self.sock.getsockname()[1]
        self.hits = 0
        self._stop = False
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop:
            try:
                conn, _ = self.sock.accept()
            except (TimeoutError, OSError):
                continue
            self.hits += 1
            conn.close()

    def close(self) -> None:
        self._stop = True
        self._thread.join(2)
        self.sock.close()


@pytest.fixture
def listener() -> Iterator[_Listener]:
    server = _Listener()
    yield server
    server.close()


@pytest.fixture
def secret_file(tmp_path: Path) -> Path:
    path = tmp_path / "secret.txt"
    path.write_text(SECRET)
    return path


def _refused(data: bytes, within, *, match: str = "DOCTYPE") -> MapFileError:
    with within(10), pytest.raises(MapFileError) as info:
        parse_map(data, source="evil.xmap")
    text = str(info.value)
    assert "\n" not in text and text.startswith("evil.xmap")
    assert match in text, text
    assert SECRET not in text
    return info.value


def test_xxe_local_file(secret_file: Path, within) -> None:
    doc = (f'<?xml version="1.0"?><!DOCTYPE MAP [<!ENTITY x SYSTEM "file://{secret_file}">]>'
           '<MAP><header name="&x;"/></MAP>').encode()
    _refused(doc, within)


def test_xxe_hidden_behind_a_long_comment_and_utf16(secret_file: Path, within) -> None:
    # Past the quick byte scan and in an encoding it cannot see: the parsed DOCTYPE is refused.
    doc = ("<?xml version='1.0' encoding='UTF-16'?><!--" + "x" * 70000 + "-->"
           f'<!DOCTYPE MAP [<!ENTITY x SYSTEM "file://{secret_file}">]>'
           '<MAP>&x;</MAP>')
    _refused(doc.encode("utf-16"), within)
    _refused(doc.replace("UTF-16", "UTF-8").encode(), within)


def test_xxe_url_fetches_nothing(listener: _Listener, within) -> None:
    doc = (f'<!DOCTYPE MAP [<!ENTITY x SYSTEM "http://127.0.0.1:{listener.port}/x">]>'
           '<MAP><header name="&x;"/></MAP>').encode()
    _refused(doc, within)
    assert listener.hits == 0


def test_external_dtd_and_parameter_entities_fetch_nothing(
        listener: _Listener, secret_file: Path, within) -> None:
    url = f"http://127.0.0.1:{listener.port}/evil.dtd"
    for doc in (
        f'<!DOCTYPE MAP SYSTEM "{url}"><MAP/>',
        f'<!DOCTYPE MAP PUBLIC "-//X//Y" "{url}"><MAP/>',
        f'<!DOCTYPE MAP [<!ENTITY % p SYSTEM "{url}"> %p;]><MAP/>',
        f'<!DOCTYPE MAP SYSTEM "file://{secret_file}"><MAP/>',
    ):
        _refused(doc.encode(), within)
    assert listener.hits == 0


def test_billion_laughs(within) -> None:
    ents = ['<!ENTITY lol "lol">'] + [
        f'<!ENTITY lol{i} "{("&lol" + (str(i - 1) if i > 1 else "") + ";") * 10}">'
        for i in range(1, 10)
    ]
    doc = ("<!DOCTYPE MAP [" + "".join(ents) + "]><MAP><header name='&lol9;'/></MAP>").encode()
    _refused(doc, within)


def test_entity_reference_without_doctype(within) -> None:
    _refused(b"<MAP><header name='&foo;'/></MAP>", within, match="not well-formed")


def test_spec_snippet_with_mismatched_tags(within) -> None:
    # Spec §9.1.3 opens <start_pos …> and closes it with </end_pos>.
    doc = map_xml(
        '<advanced_curve class_name="BezierPath" id="1" curve_type="straight_line">',
        '<start_pos class_name="LandMark" id="1">',
        '<pos x="0.399673" y="0.000955" />',
        "</end_pos>",
        "</advanced_curve>",
    )
    err = _refused(doc, within, match="not well-formed XML")
    assert "start_pos" in str(err) and "end_pos" in str(err)
    assert err.line == 6


def test_truncated_files(field_map_path: Path, within) -> None:
    data = field_map_path.read_bytes()
    for cut in range(1, len(data), max(1, len(data) // 40)):
        with within(5), pytest.raises(MapFileError) as info:
            parse_map(data[:cut], source="cut.xmap")
        assert str(info.value).startswith("cut.xmap")


def test_undeclared_gbk_is_refused_with_a_hint(within) -> None:
    doc = map_xml(point_xml(1, 0, 0).replace('instance_name=""', 'instance_name="充电点"'))
    err = _refused(doc.decode().encode("gbk"), within, match="UTF-8")
    assert "encoding" in str(err)


def test_declared_encodings_are_honoured() -> None:
    text = map_xml(point_xml(1, 0, 0).replace('instance_name=""', 'instance_name="充电点"'))
    body = text.decode()
    gbk = ('<?xml version="1.0" encoding="GBK"?>' + body).encode("gbk")
    assert parse_map(gbk).point(1).name == "充电点"
    utf16 = ('<?xml version="1.0" encoding="UTF-16"?>' + body).encode("utf-16")
    assert parse_map(utf16).point(1).name == "充电点"
    bom = b"\xef\xbb\xbf" + text
    assert parse_map(bom).point(1).name == "充电点"


def test_unknown_declared_encoding(within) -> None:
    _refused(b'<?xml version="1.0" encoding="no-such-enc"?><MAP/>', within, match="encoding")


def test_200_mb_file_is_refused_before_reading(tmp_path: Path, within) -> None:
    big = tmp_path / "huge.xmap"
    with open(big, "wb") as fh:
        fh.write(b"<MAP>")
        fh.truncate(200 * 1024 * 1024)  # sparse: no 200 MB written
    with within(5), pytest.raises(MapFileError) as info:
        load_map(big)
    text = str(info.value)
    assert "200.0 MB" in text and "100.0 MB" in text and "--max-size" in text


def test_size_limit_boundary(tmp_path: Path) -> None:
    data = map_xml(point_xml(1, 0, 0))
    path = tmp_path / "m.xmap"
    path.write_bytes(data)
    assert len(load_map(path, max_bytes=len(data)).points) == 1
    with pytest.raises(MapFileError, match="refused"):
        load_map(path, max_bytes=len(data) - 1)
    with pytest.raises(MapFileError, match="refused"):
        parse_map(data, max_bytes=10)


def test_deep_nesting(within) -> None:
    _refused(b"<MAP>" + b"<a>" * 100_000 + b"</a>" * 100_000 + b"</MAP>", within,
             match="not well-formed")


@pytest.mark.parametrize("data", [b"", b"   \n\t", b"\x00\x01\x02garbage", b"PK\x03\x04zip",
                                  b"<MAP>", b"<MAP></MAP><MAP/>"])
def test_junk(data: bytes, within) -> None:
    with within(5), pytest.raises(MapFileError):
        parse_map(data, source="junk.xmap")


def test_not_a_file(tmp_path: Path) -> None:
    with pytest.raises(MapFileError, match="no such file"):
        load_map(tmp_path / "absent.xmap")
    with pytest.raises(MapFileError, match="directory"):
        load_map(tmp_path)


def test_cli_prints_one_line_and_no_traceback(tmp_path: Path, capsys, secret_file) -> None:
    evil = tmp_path / "evil.xmap"
    evil.write_text(f'<!DOCTYPE MAP [<!ENTITY x SYSTEM "file://{secret_file}">]><MAP>&x;</MAP>')
    for action in (["info"], ["validate"], ["route"]):
        argv = ["map", *action, str(evil)] + (["1", "2"] if action == ["route"] else [])
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and err.startswith("kctool: error: ")
        assert "Traceback" not in err and SECRET not in err


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.binary(max_size=400))
def test_random_bytes_parse_or_raise_map_error(data: bytes) -> None:
    try:
        parse_map(data)
    except MapFileError:
        pass


@settings(max_examples=150, deadline=None)
@given(st.integers(min_value=0), st.integers(min_value=0, max_value=255))
def test_corrupted_real_map_parses_or_raises_map_error(pos: int, byte: int) -> None:
    from maptexts import curve_xml
    base = map_xml(point_xml(1, 0, 0), point_xml(2, 1, 0),
                   curve_xml(1, (1, 0, 0), (2, 1, 0), ctype="bezier_curve", c1=(0.3, 0.2),
                             c2=(0.6, 0.2)))
    data = bytearray(base)
    data[pos % len(data)] = byte
    try:
        parse_map(bytes(data))
    except MapFileError:
        pass
