"""A URDF's numbers checked before Pinocchio: one line naming the link or joint."""

from __future__ import annotations

import pytest
from independent import ONE_LINK

import rrp_pin
from rrp_pin.model.urdf_check import chain_summary, check_urdf, parse_urdf

GOOD = ONE_LINK.format(effort=10)


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ('<mass value="2"/>', '<mass value="-2"/>', r"link arm has a negative mass \(-2 kg\)"),
        ('<mass value="2"/>', '<mass value="nan"/>', r"link arm: mass value='nan' is not finite"),
        ('<mass value="2"/>', '<mass value="two"/>', r"link arm: mass value='two' is not a number"),
        ('ixx="1e-3"', 'ixx="-1e-3"', r"link arm has a negative moment of inertia"),
        ('<origin xyz="0.25 0 0"/>', '<origin xyz="0.25 inf 0"/>', r"link arm: origin xyz="),
        ('<origin xyz="0.5 0 0"/>', '<origin xyz="nan 0 0"/>', r"joint t: origin xyz='nan 0 0'"),
        ('<axis xyz="0 -1 0"/>', '<axis xyz="0 0 0"/>', r"joint j has a zero axis"),
        ('effort="10"', 'effort="-10"', r"joint j has a negative effort limit \(-10\)"),
        ('velocity="1"', 'velocity="nan"', r"joint j: limit velocity='nan' is not finite"),
        ('lower="-3" upper="3"', 'lower="3" upper="-3"', r"joint j has lower limit 3 above"),
    ],
)
def test_bad_numbers_name_the_link_or_joint(old, new, message):
    assert old in GOOD
    with pytest.raises(
        rrp_pin.ModelBuildError, match=r"^cannot build a model from arm.urdf: " + message
    ):
        check_urdf(GOOD.replace(old, new), "arm.urdf")


def test_broken_xml_gives_its_line_and_column():
    broken = GOOD.replace('<link name="tip"/>', '<link name="tip">')
    with pytest.raises(
        rrp_pin.ModelBuildError, match=r"not valid XML at line 10, column \d+ \(mismatched tag"
    ):
        check_urdf(broken, "arm.urdf")
    with pytest.raises(rrp_pin.ModelBuildError, match=r"the root element is <sdf>, not <robot>"):
        parse_urdf("<sdf/>", "arm.sdf")


def test_a_good_urdf_passes_and_its_chain_is_summarised():
    summary = chain_summary(check_urdf(GOOD, "arm.urdf"))
    assert (summary.links, summary.driven, summary.mimic, summary.tip) == (3, ("j",), (), "tip")


def test_the_suggested_tip_is_at_the_end_of_the_longest_chain():
    tree = """<robot name="y">
      <link name="base"/><link name="a"/><link name="b"/><link name="c"/>
      <link name="tool0"/><link name="zz"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="a"/></joint>
      <joint name="j2" type="continuous"><parent link="a"/><child link="b"/></joint>
      <joint name="j3" type="prismatic"><parent link="base"/><child link="c"/></joint>
      <joint name="f1" type="fixed"><parent link="b"/><child link="zz"/></joint>
      <joint name="f2" type="fixed"><parent link="b"/><child link="tool0"/></joint>
    </robot>"""
    summary = chain_summary(parse_urdf(tree, "y"))
    assert summary.driven == ("j1", "j2", "j3")
    assert summary.tip == "tool0"  # zz is as deep; a tool's name goes first
