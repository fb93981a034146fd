"""The plugin loads with LoadPlugin() (in pvpython here) and defines its proxies.

    pvpython TestLoadPlugin.py --plugin StochasticTetra.so [--data-dir DIR]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import Show  # noqa: E402


def main():
    args = t.parse_args(__doc__)
    t.load_plugin(args.plugin)
    manager = servermanager.ProxyManager()
    t.check(manager.GetPrototypeProxy("mappers", "StochasticTetrahedraMapper") is not None,
            "the mapper proxy StochasticTetrahedraMapper is defined")
    view = t.make_view((64, 64))
    display = Show(t.read_grid(args.data_dir), view)
    t.check("Stochastic Volume" in display.GetProperty("Representation").Available,
            "an unstructured grid's representations include 'Stochastic Volume'")
    display.SetRepresentationType("Stochastic Volume")
    t.check(display.Representation == "Stochastic Volume" and display.RepetitionCount == 32,
            "'Stochastic Volume' is selected; RepetitionCount has the mapper's default, 32")
    print("TestLoadPlugin: all checks passed")


if __name__ == "__main__":
    main()
