"""benthic.explore(): the CLI's `benthic explore` from Python, over the same library server
(benthic_tasks::explore): it serves the page's files from a background thread, shows the page in
Jupyter, refuses what the CLI refuses, and stops."""

import urllib.error
import urllib.request

import pytest

import benthic

MODULE = "pkg/benthic_web_bg.wasm"


def page(tmp_path):
    (tmp_path / "index.html").write_text("<p>benthic page</p>")
    (tmp_path / "pkg").mkdir()
    (tmp_path / MODULE).write_bytes(b"\0asm\1\0\0\0")
    return tmp_path


def test_it_serves_the_page_and_its_module_then_stops(tmp_path):
    with benthic.explore(dir=page(tmp_path), build="never") as ex:
        assert ex.serving and ex.port > 0
        assert ex.url == f"http://127.0.0.1:{ex.port}/"
        with urllib.request.urlopen(ex.url + "?alpha0=2.25&gamma=0.1") as r:
            assert r.headers["Content-Type"].startswith("text/html")
            assert r.read() == b"<p>benthic page</p>"
        with urllib.request.urlopen(ex.url + MODULE) as r:
            assert r.headers["Content-Type"] == "application/wasm"
            assert r.read() == b"\0asm\1\0\0\0"
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(ex.url + "no-such-file")
        assert e.value.code == 404
        assert f'src="{ex.url}"' in ex._repr_html_()
    assert not ex.serving
    # Nothing answers any more: refused, or reset while tiny_http's accept thread winds down.
    with pytest.raises(OSError):
        urllib.request.urlopen(ex.url, timeout=5)
    ex.stop()  # again: nothing


def test_it_refuses_what_the_cli_refuses(tmp_path):
    with pytest.raises(ValueError, match="no index.html there"):
        benthic.explore(dir=tmp_path)
    (tmp_path / "index.html").write_text("page")
    with pytest.raises(ValueError, match="the explorer is not built"):
        benthic.explore(dir=tmp_path, build="never")
    with pytest.raises(ValueError, match="build"):
        benthic.explore(dir=page(tmp_path), build="sometimes")
    with pytest.raises(ValueError, match="unknown field"):
        benthic.explore(dir=tmp_path, colour="red")
    with pytest.raises(ValueError, match="port"):
        benthic.explore(port=70000)


@pytest.mark.parametrize(
    "port", [70000, 65536, -1, 2**63 - 1, -(2**63), 2**63, 2**64, 2**200, -(2**63) - 1, -(2**70)]
)
def test_every_port_out_of_range_is_the_same_value_error(tmp_path, port):
    # Past 64 bits PyO3's conversion raised an OverflowError ("Python int too large to convert
    # to C long") naming neither the keyword nor what it allows.
    with pytest.raises(ValueError) as e:
        benthic.explore(port=port, dir=page(tmp_path), build="never")
    assert str(e.value) == f"explore: port: invalid value: integer `{port}`, expected u16"


def test_a_numpy_port_out_of_range_is_the_same_value_error(tmp_path):
    np = pytest.importorskip("numpy")
    with pytest.raises(ValueError) as e:
        benthic.explore(port=np.uint64(2**63), dir=page(tmp_path), build="never")
    assert str(e.value) == "explore: port: invalid value: integer `9223372036854775808`, expected u16"


@pytest.mark.parametrize("port", [True, 8000.0, "8000", None])
def test_a_port_that_is_not_an_integer_is_a_type_error(tmp_path, port):
    with pytest.raises(TypeError):
        benthic.explore(port=port, dir=page(tmp_path), build="never")
