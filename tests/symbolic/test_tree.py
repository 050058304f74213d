import numpy as np
import pytest
import sympy
from independent import MIMIC, load_urdf

from rrp_pin.errors import ModelBuildError
from rrp_pin.symbolic.exact import ExactNumbers
from rrp_pin.symbolic.tree import ExactTree

# Every joint kind, origins with rpy, an axis that is not a unit vector, a branch.
KINDS = """<robot name="kinds">
  <link name="base"/>
  <link name="a"><inertial><origin xyz="0.1 0.02 0"/><mass value="1.5"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"/>
  <link name="c"/>
  <link name="side"/>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
    <origin xyz="0 0 0.3" rpy="0.1 -0.2 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="b"/>
    <origin xyz="0.2 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="1 1 0"/></joint>
  <joint name="j3" type="prismatic"><parent link="b"/><child link="c"/>
    <origin xyz="0 0.05 0.1"/><axis xyz="0 0.6 0.8"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="a"/><child link="side"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="-2" offset="0.25"/></joint>
  <joint name="t" type="fixed"><parent link="c"/><child link="tip"/>
    <origin xyz="0.07 0 0" rpy="0 0.4 0"/></joint>
</robot>
"""


def test_link_poses_match_yourdfpy_for_every_joint_kind():
    tree = ExactTree.read(KINDS, ExactNumbers(snap_tol_rad=None))
    reference = load_urdf(KINDS)
    q_symbols = sympy.symbols("q1:4")
    values = dict(zip(("j1", "j2", "j3"), q_symbols, strict=True))
    values["j4"] = -2 * q_symbols[0] + sympy.Rational(1, 4)
    poses = tree.poses(values)
    links = ("a", "b", "c", "side", "tip")
    pose_of = sympy.lambdify(q_symbols, [poses[link] for link in links])
    rng = np.random.default_rng(2)
    for _ in range(10):
        q = rng.uniform(-1.5, 1.5, 3) * (1, 1, 0.2)
        reference.update_cfg(q)
        for link, (rot, pos) in zip(links, pose_of(*q), strict=True):
            expected = reference.get_transform(link, "base")
            np.testing.assert_allclose(np.ravel(pos), expected[:3, 3], atol=1e-13)
            np.testing.assert_allclose(rot, expected[:3, :3], atol=1e-13)


def test_joints_links_and_chain_are_read_as_written():
    tree = ExactTree.read(MIMIC.format(kind="continuous"), ExactNumbers())
    assert tree.root == "base"
    assert list(tree.joints) == ["j1", "j2", "t"]
    assert tree.joints["j2"].mimic == ("j1", sympy.Rational(1, 2), sympy.Rational(1, 10))
    assert tree.joints["j1"].kind == "continuous"
    assert tree.joints["j1"].axis == sympy.Matrix([0, -1, 0])
    assert [link.name for link in tree.links] == ["l1", "l2"]
    assert tree.links[1].mass == 2
    assert [j.name for j in tree.chain("tip")] == ["j1", "j2", "t"]


def test_a_non_unit_axis_is_normalised_exactly():
    tree = ExactTree.read(KINDS, ExactNumbers())
    assert tree.joints["j2"].axis == sympy.Matrix([1, 1, 0]) / sympy.sqrt(2)
    assert tree.joints["j3"].axis == sympy.Matrix([0, sympy.Rational(3, 5), sympy.Rational(4, 5)])


@pytest.mark.parametrize("kind", ["floating", "planar"])
def test_a_joint_without_one_coordinate_is_refused(kind):
    text = MIMIC.format(kind=kind)
    with pytest.raises(ModelBuildError, match=f"joint j1: a {kind} joint has no single coordinate"):
        ExactTree.read(text, ExactNumbers())


def test_two_trees_are_refused():
    text = MIMIC.format(kind="revolute").replace(
        '<link name="tip"/>', '<link name="tip"/><link name="loose"/>'
    )
    with pytest.raises(ModelBuildError, match="the links form 2 trees, not one"):
        ExactTree.read(text, ExactNumbers())


def test_a_moving_joint_without_a_value_is_refused():
    tree = ExactTree.read(MIMIC.format(kind="revolute"), ExactNumbers())
    with pytest.raises(ModelBuildError, match="j2: the joint has no value"):
        tree.poses({"j1": sympy.Symbol("q")})
