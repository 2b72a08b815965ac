"""campus_core.Registry: names -> components, lazy references, messages that list the names."""

from __future__ import annotations

import sys

import pytest

from campus_core import Registry, UnknownNameError


class Alpha:
    """Alpha: the first entry.

    More text that the summary leaves out.
    """


def beta() -> str:
    return "beta"


def test_register_get_and_order():
    reg: Registry[object] = Registry("widget")
    assert reg.register("alpha", Alpha) is Alpha
    reg.register("beta", beta, summary="the second")
    assert reg.get("alpha") is Alpha and reg.get("beta") is beta
    assert reg.names() == ("alpha", "beta") and list(reg) == ["alpha", "beta"]
    assert len(reg) == 2 and "alpha" in reg and "gamma" not in reg
    e_alpha, e_beta = reg.entries()
    assert (e_alpha.name, e_alpha.summary) == ("alpha", "Alpha: the first entry.")
    assert e_beta.summary == "the second"
    assert "widget" in repr(reg) and "alpha, beta" in repr(reg)


def test_decorator_returns_the_class_unchanged():
    reg: Registry[type] = Registry("widget")

    @reg.register("gamma", summary="a decorated class")
    class Gamma:
        pass

    assert reg.get("gamma") is Gamma and Gamma.__name__ == "Gamma"
    assert reg.entries()[0].summary == "a decorated class"


def test_duplicate_names_are_refused_unless_replaced():
    reg: Registry[object] = Registry("widget")
    reg.register("alpha", Alpha)
    reg.register("alpha", Alpha)  # the same object again is harmless
    with pytest.raises(ValueError, match="a widget named 'alpha' is already registered"):
        reg.register("alpha", beta)
    assert reg.get("alpha") is Alpha
    reg.register("alpha", beta, replace=True)
    assert reg.get("alpha") is beta and reg.names() == ("alpha",)


@pytest.mark.parametrize("name", ["", "two words", "tab\there"])
def test_bad_names_are_refused(name):
    with pytest.raises(ValueError, match="non-empty without spaces"):
        Registry("widget").register(name, Alpha)


def test_unknown_name_lists_the_known_ones():
    reg: Registry[object] = Registry("shuttle policy")
    reg.register("least_visited", Alpha)
    reg.register("width_gain", beta)
    with pytest.raises(UnknownNameError) as exc:
        reg.get("fastest")
    assert str(exc.value) == ("unknown shuttle policy 'fastest'; known: least_visited, "
                              "width_gain")
    assert isinstance(exc.value, KeyError)  # callers that catch KeyError still do


def test_lazy_reference_is_imported_on_first_get_only(tmp_path, monkeypatch):
    (tmp_path / "lazy_widget_mod.py").write_text(
        "class Outer:\n    class Inner:\n        '''The inner one.'''\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    reg: Registry[object] = Registry("widget")
    reg.register("inner", "lazy_widget_mod:Outer.Inner", summary="nested")
    assert "lazy_widget_mod" not in sys.modules  # registering imports nothing
    assert reg.names() == ("inner",) and reg.entries()[0].obj == "lazy_widget_mod:Outer.Inner"
    obj = reg.get("inner")
    assert "lazy_widget_mod" in sys.modules
    assert obj is sys.modules["lazy_widget_mod"].Outer.Inner
    assert reg.entries()[0].obj is obj and reg.entries()[0].summary == "nested"
    monkeypatch.delitem(sys.modules, "lazy_widget_mod")


def test_a_reference_without_a_colon_is_refused():
    with pytest.raises(ValueError, match="'module:attribute'"):
        Registry("widget").register("x", "campus_scenario.policy.LeastVisited")


def test_a_broken_reference_fails_when_used():
    reg: Registry[object] = Registry("widget")
    reg.register("ghost", "campus_core.registry:NoSuchThing")
    with pytest.raises(AttributeError, match="NoSuchThing"):
        reg.get("ghost")


def test_unregister():
    reg: Registry[object] = Registry("widget")
    reg.register("alpha", Alpha)
    reg.unregister("alpha")
    reg.unregister("alpha")  # removing twice is harmless
    assert reg.names() == ()
    with pytest.raises(UnknownNameError, match=r"known: $"):
        reg.get("alpha")


def test_the_projects_registries_name_their_built_ins_without_importing_them():
    """The registry modules import none of their entries (checked in a fresh interpreter:
    this process may have imported them already)."""
    import subprocess

    code = ("import sys; from campus_scenario.policies import POLICIES; "
            "from campus_scenario.perceptions import PERCEPTIONS; "
            "print(POLICIES.names(), PERCEPTIONS.names(), "
            "[m for m in ('campus_scenario.policy', 'campus_scenario.active_sensing', "
            "'campus_scenario.oracle', 'campus_scenario.fusion_bridge', 'fusion') "
            "if m in sys.modules])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "('least_visited', 'width_gain') ('oracle', 'fusion') []"


def _fresh_plugins(monkeypatch):
    import campus_core.registry as registry

    monkeypatch.setattr(registry, "_plugins_imported", False)
    return registry


def test_plugins_named_in_the_environment_register_on_first_use(tmp_path, monkeypatch):
    registry = _fresh_plugins(monkeypatch)
    reg: Registry[object] = Registry("widget")
    (tmp_path / "my_widgets.py").write_text(
        "import test_registry_target as t\nt.REG.register('mine', int)\n")
    target = tmp_path / "test_registry_target.py"
    target.write_text("")
    monkeypatch.syspath_prepend(str(tmp_path))
    import test_registry_target

    test_registry_target.REG = reg
    monkeypatch.setenv(registry.PLUGINS_ENV, " my_widgets , ")
    assert reg.names() == ("mine",)  # imported on the first read, once
    assert reg.get("mine") is int
    monkeypatch.delitem(sys.modules, "my_widgets")
    assert reg.names() == ("mine",) and "my_widgets" not in sys.modules


def test_a_plugin_that_cannot_be_imported_is_one_line(monkeypatch):
    registry = _fresh_plugins(monkeypatch)
    monkeypatch.setenv(registry.PLUGINS_ENV, "no_such_plugin_module")
    with pytest.raises(registry.PluginError) as exc:
        Registry("widget").names()
    assert str(exc.value) == ("CAMPUS_MOD_PLUGINS: cannot import 'no_such_plugin_module' "
                              "(ModuleNotFoundError: No module named 'no_such_plugin_module')")


def test_installed_entry_points_are_registered_lazily(monkeypatch):
    import importlib.metadata as md

    _fresh_plugins(monkeypatch)
    eps = md.EntryPoints([md.EntryPoint("dumps", "json:dumps", "campus_mod.widgets")])
    seen = []

    def entry_points(group):
        seen.append(group)
        return eps.select(group=group)

    monkeypatch.setattr(md, "entry_points", entry_points)
    reg: Registry[object] = Registry("widget", group="widgets")
    reg.register("alpha", Alpha)
    assert reg.names() == ("alpha", "dumps") and seen == ["campus_mod.widgets"]
    import json

    assert reg.get("dumps") is json.dumps
    assert reg.entries()[1].summary == "from json:dumps"
