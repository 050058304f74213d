"""The in-process window writes what meshcat's own server writes."""

import base64
import contextlib
import io
import re

import meshcat
import pytest

from rrp_pin.outputs import scene
from rrp_pin.outputs.meshcat_window import RecordingWindow

_UUID = re.compile(rb"[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}")


def _commands(html: str) -> list[bytes]:
    """Every drawing command of a snapshot, its random object ids blanked."""
    return [_UUID.sub(b"UUID", base64.b64decode(b)) for b in re.findall(r'base64,([^"]+)', html)]


def test_the_snapshot_equals_the_servers_but_for_object_ids(task_analysis, monkeypatch):
    mine = scene.render_scene(task_analysis).html

    def server_window() -> object:
        with contextlib.redirect_stdout(io.StringIO()):
            return meshcat.Visualizer().window

    monkeypatch.setattr(scene, "RecordingWindow", server_window)
    theirs = scene.render_scene(task_analysis).html
    assert _commands(mine) == _commands(theirs)
    assert re.sub(r'base64,[^"]+', "", mine) == re.sub(r'base64,[^"]+', "", theirs)
    assert len(_commands(mine)) > 50


def test_a_command_meshcat_refuses_is_an_error():
    window = RecordingWindow()

    class Unknown:
        def lower(self) -> dict:
            return {"type": "no_such_command", "path": "/meshcat/x"}

    with pytest.raises(RuntimeError, match="meshcat refused no_such_command"):
        window.send(Unknown())
