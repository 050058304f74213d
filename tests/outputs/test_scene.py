"""The meshcat snapshot, decoded: what it draws, where, and how it moves (no browser needed)."""

from __future__ import annotations

import base64
import html
import itertools
import os
import re
from pathlib import Path

import numpy as np
import pytest
import umsgpack
from independent import link_centres, load_urdf, visual_colours

import rrp_pin
from rrp_pin.outputs.scene import ANIMATION_FPS, END_HOLD_S, scene_html

BLOB = re.compile(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)")


def _commands(html: str) -> list[dict]:
    return [umsgpack.unpackb(base64.b64decode(blob)) for blob in BLOB.findall(html)]


def _objects(commands: list[dict]) -> dict[str, dict]:
    return {c["path"]: c["object"] for c in commands if c["type"] == "set_object"}


def _transforms(commands: list[dict]) -> dict[str, np.ndarray]:
    return {
        c["path"]: np.array(c["matrix"], dtype=float).reshape(4, 4).T
        for c in commands
        if c["type"] == "set_transform"
    }


def _clips(commands: list[dict]) -> tuple[dict[str, dict], dict]:
    (command,) = [c for c in commands if c["type"] == "set_animation"]
    return {a["path"]: a["clip"] for a in command["animations"]}, command["options"]


def _track(clip: dict, name: str) -> tuple[np.ndarray, np.ndarray]:
    (track,) = [t for t in clip["tracks"] if t["name"] == name]
    return (
        np.array([k["time"] for k in track["keys"]]),
        np.array([k["value"] for k in track["keys"]], dtype=float),
    )


def _children() -> set[int]:
    me, found = os.getpid(), set()
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == me:
            found.add(int(stat.parent.name))
    return found


@pytest.fixture(scope="module")
def seed() -> tuple[rrp_pin.Analysis, rrp_pin.Arm, list[dict]]:
    arm = rrp_pin.build_arm()
    analysis = rrp_pin.analyze(rrp_pin.Case(arm=arm.spec), arm)
    return analysis, arm, _commands(scene_html(analysis, arm))


def test_the_page_is_self_contained_and_the_server_is_gone(seed):
    analysis, arm, _ = seed
    before = _children()
    html = scene_html(analysis, arm)
    assert _children() == before
    assert "new MeshCat.Viewer(" in html
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=", html)


def test_every_urdf_visual_is_drawn_in_its_urdf_colour(seed):
    _, arm, commands = seed
    objects = _objects(commands)
    colours = visual_colours(arm.urdf)
    assert sorted(colours) == ["base", "link1", "link2", "link3"]
    for link, (r, g, b, _) in colours.items():
        drawn = objects[f"/meshcat/rrp/visuals/{link}_0"]
        assert drawn["geometries"][0]["type"] == "CylinderGeometry"
        colour = int(r * 255) * 65536 + int(g * 255) * 256 + int(b * 255)
        assert drawn["materials"][0]["color"] == colour


def test_centre_of_mass_markers_are_sized_by_mass_and_follow_the_links(seed):
    analysis, arm, commands = seed
    robot = load_urdf(arm.urdf)
    objects, transforms = _objects(commands), _transforms(commands)
    clips, _ = _clips(commands)
    centres = link_centres(robot, analysis.q[0])
    assert sorted(centres) == ["link1", "link2", "link3"]
    radii = {link: objects[f"/meshcat/com/{link}"]["geometries"][0]["radius"] for link in centres}
    heaviest = max(mass for mass, _ in centres.values())
    for link, (mass, centre) in centres.items():
        assert radii[link] / max(radii.values()) == pytest.approx((mass / heaviest) ** (1 / 3))
        np.testing.assert_allclose(transforms[f"/meshcat/com/{link}"][:3, 3], centre, atol=1e-12)
        _, positions = _track(clips[f"/meshcat/com/{link}"], ".position")
        expected = [link_centres(robot, q)[link][1] for q in analysis.q]
        np.testing.assert_allclose(positions[:-1], expected, atol=1e-12)


def test_the_animation_runs_through_the_samples_and_holds_the_end(seed):
    analysis, _, commands = seed
    clips, options = _clips(commands)
    assert options == {"play": True, "repetitions": float("inf")}
    times, tips = _track(clips["/meshcat/force"], ".position")
    expected_times = np.append(analysis.t_s, analysis.t_s[-1] + END_HOLD_S) * ANIMATION_FPS
    np.testing.assert_allclose(times, expected_times, rtol=1e-15)
    np.testing.assert_allclose(tips[:-1], analysis.p_m, atol=1e-15)
    np.testing.assert_array_equal(tips[-1], tips[-2])
    assert {f"/meshcat/rrp/visuals/link{k}_0" for k in (1, 2, 3)} <= set(clips)
    _, start = _track(clips["/meshcat/rrp/visuals/link3_0"], ".position")
    assert np.linalg.norm(start[-1] - start[0]) > 0.01  # link 3 moves by centimetres


def test_path_force_and_world_frame_are_drawn(seed):
    analysis, _, commands = seed
    objects, transforms = _objects(commands), _transforms(commands)
    path = analysis.case.task().segments[0].path
    tube = objects["/meshcat/path/tube_1"]["geometries"][0]
    assert tube["height"] == pytest.approx(path.length_m)
    pose = transforms["/meshcat/path/tube_1"]
    np.testing.assert_allclose(pose[:3, 3], 0.5 * (path.start_m + path.end_m), atol=1e-15)
    np.testing.assert_allclose(pose[:3, 1], path.direction, atol=1e-12)  # cylinder axis is y
    np.testing.assert_allclose(transforms["/meshcat/path/point_1"][:3, 3], path.end_m, atol=1e-15)
    force = np.array(analysis.case.force_world)
    arrow = transforms["/meshcat/force"]
    np.testing.assert_allclose(arrow[:3, 1], force / np.linalg.norm(force), atol=1e-12)
    np.testing.assert_allclose(arrow[:3, 3], analysis.p_m[0], atol=1e-15)
    assert objects["/meshcat/force/head"]["geometries"][0]["radiusTop"] == 0.0
    assert objects["/meshcat/world_frame"]["object"]["type"] == "LineSegments"


def test_the_camera_frames_the_move_from_outside(seed):
    analysis, _, commands = seed
    shift = _transforms(commands)["/meshcat"][:3, 3]
    (camera,) = [c for c in commands if c["path"] == "/Cameras/default/rotated/<object>"]
    x, y_up, minus_y = camera["value"]
    eye_world = np.array([x, -minus_y, y_up]) - shift  # back from meshcat's y-up frame
    middle = -shift
    assert np.linalg.norm(analysis.p_m.mean(axis=0) - middle) < 0.08
    assert np.min(np.linalg.norm(analysis.p_m - eye_world, axis=1)) > 0.1


def test_the_scene_object_shows_itself_inline_and_saves_the_page(seed, tmp_path):
    analysis, _, commands = seed
    scene = rrp_pin.make_scene(analysis)  # the analysis's own arm
    assert [(c["type"], c.get("path")) for c in _commands(scene.html)] == [
        (c["type"], c.get("path")) for c in commands
    ]  # the same drawing (meshcat's object ids differ from page to page)
    frame = re.fullmatch(r'<iframe srcdoc="([^"]*)" style="[^"]*"></iframe>', scene._repr_html_())
    assert frame is not None
    assert html.unescape(frame.group(1)) == scene.html
    path = scene.save(tmp_path / "scene.html")
    assert path.read_text(encoding="utf-8") == scene.html


def test_a_task_is_drawn_as_its_polyline_and_played_whole(task_analysis):
    commands = _commands(scene_html(task_analysis))
    objects, transforms = _objects(commands), _transforms(commands)
    points = task_analysis.task.points_m
    for k in range(len(points)):
        np.testing.assert_allclose(
            transforms[f"/meshcat/path/point_{k}"][:3, 3], points[k], atol=1e-15
        )
    for k, (start, end) in enumerate(itertools.pairwise(points), 1):
        tube = objects[f"/meshcat/path/tube_{k}"]["geometries"][0]
        assert tube["height"] == pytest.approx(np.linalg.norm(end - start))
        pose = transforms[f"/meshcat/path/tube_{k}"]
        np.testing.assert_allclose(pose[:3, 3], 0.5 * (start + end), atol=1e-15)
        direction = (end - start) / np.linalg.norm(end - start)
        np.testing.assert_allclose(pose[:3, 1], direction, atol=1e-12)
    clips, _ = _clips(commands)
    times, tips = _track(clips["/meshcat/force"], ".position")
    np.testing.assert_allclose(times[:-1], task_analysis.t_s * ANIMATION_FPS, rtol=1e-15)
    np.testing.assert_allclose(tips[:-1], task_analysis.p_m, atol=1e-15)
    for via in points[1:-1]:
        assert np.min(np.linalg.norm(tips - via, axis=1)) == 0.0  # it stops at every via point


def test_a_long_run_is_animated_on_a_few_hundred_key_frames():
    from rrp_pin.outputs.scene import MAX_KEY_FRAMES, key_frames

    np.testing.assert_array_equal(key_frames(27), np.arange(27))
    frames = key_frames(100_000)
    assert len(frames) == MAX_KEY_FRAMES
    assert (frames[0], frames[-1]) == (0, 99_999)
    assert np.all(np.diff(frames) > 0)
    analysis = rrp_pin.analyze(rrp_pin.Case(rate_hz=400.0))  # 953 samples
    clips, _ = _clips(_commands(scene_html(analysis)))
    times, tips = _track(clips["/meshcat/force"], ".position")
    assert len(times) == MAX_KEY_FRAMES + 1  # and the held end
    np.testing.assert_allclose(tips[:-1], analysis.p_m[key_frames(len(analysis.t_s))], atol=1e-15)


def test_the_force_polytope_rides_the_tip_one_at_a_time(seed):
    from rrp_pin.outputs.scene import CapabilityDrawing

    analysis, _, commands = seed
    objects = _objects(commands)
    drawn = sorted(
        int(p.rsplit("/", 1)[1]) for p in objects if p.startswith("/meshcat/capability/")
    )
    assert len(drawn) == len(analysis.t_s)  # 27 samples, all key frames, all bounded
    positions = {
        k: np.frombuffer(
            objects[f"/meshcat/capability/{k}"]["geometries"][0]["data"]["attributes"]["position"][
                "array"
            ].data,
            dtype=np.float32,
        ).reshape(-1, 3)
        for k in drawn
    }
    # One scale for every polytope: the drawn points are the forces times it.
    scales = [
        np.linalg.norm(positions[k], axis=1)
        / np.linalg.norm(analysis.polytopes[k].vertices, axis=1)
        for k in drawn
    ]
    scale = float(np.median(np.concatenate(scales)))
    for k in drawn:
        np.testing.assert_allclose(positions[k], scale * analysis.polytopes[k].vertices, rtol=1e-6)
    assert CapabilityDrawing.plan(analysis, drawn, 1.0).newtons_per_metre > 0
    initial = {
        c["path"]: c["value"]
        for c in commands
        if c["type"] == "set_property" and c["path"].startswith("/meshcat/capability/")
    }
    assert [p for p, shown in initial.items() if shown] == ["/meshcat/capability/0"]
    clips, _ = _clips(commands)
    frames = analysis.t_s * ANIMATION_FPS
    for i, k in enumerate(drawn[1:-1], 1):
        times, shown = _track(clips[f"/meshcat/capability/{k}"], ".visible")
        np.testing.assert_allclose(times, [0.0, frames[i], frames[i + 1]], rtol=1e-12)
        assert shown.tolist() == [0.0, 1.0, 0.0]
    _, tips = _track(clips["/meshcat/capability"], ".position")
    np.testing.assert_allclose(tips[:-1], analysis.p_m, atol=1e-15)


def test_a_payload_is_drawn_at_its_centre_and_the_links_markers_stay_their_own(seed):
    from independent import tip_position

    from rrp_pin.robot.payload import Payload

    _, arm, bare_commands = seed
    case = rrp_pin.Case(arm=arm.spec, payload_mass_kg=1.5, payload_com_m=(0.0, 0.0, 0.03))
    analysis = rrp_pin.analyze(case, arm)
    commands = _commands(scene_html(analysis, arm))
    objects, transforms = _objects(commands), _transforms(commands)
    assert analysis.arm.payload == Payload(1.5, (0.0, 0.0, 0.03))
    assert objects["/meshcat/payload"]["geometries"][0]["type"] == "SphereGeometry"
    robot = load_urdf(arm.urdf)
    q = analysis.q[0]
    robot.update_cfg(dict(zip(arm.joint_names, q, strict=True)))
    tip = robot.get_transform("tip")
    expected = tip[:3, :3] @ np.array([0.0, 0.0, 0.03]) + tip_position(robot, q)
    np.testing.assert_allclose(transforms["/meshcat/payload"][:3, 3], expected, atol=1e-12)
    bare = _transforms(bare_commands)
    for link in ("link1", "link2", "link3"):
        np.testing.assert_allclose(
            transforms[f"/meshcat/com/{link}"], bare[f"/meshcat/com/{link}"], atol=1e-12
        )


def test_a_trajectorys_tip_path_is_drawn_as_a_line_through_its_samples(seed_arm):
    t = np.linspace(0.0, 1.0, 41)
    q = np.column_stack([0.3 * t, 0.2 * np.sin(t), np.full_like(t, 0.1)])
    analysis = rrp_pin.analyze_trajectory(seed_arm, t, q)
    objects = _objects(_commands(scene_html(analysis)))
    assert not any("/path/tube" in path for path in objects)
    line = objects["/meshcat/path/line"]["geometries"][0]
    points = np.frombuffer(line["data"]["attributes"]["position"]["array"].data, dtype=np.float32)
    expected = np.array([seed_arm.fk(row) for row in q], dtype=np.float32)
    np.testing.assert_allclose(points.reshape(-1, 3), expected, atol=1e-7)
