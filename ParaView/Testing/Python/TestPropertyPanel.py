"""What ParaView's property panel shows of the mapper's settings, read from the
proxy's XML in pvpython: the "Stochastic Tetrahedra" group of the
representation holds them in order, each with its label, domain (range,
enumeration entries, boolean), default, panel visibility, and a documentation
(the panel's tooltip) that states the default and, for a range, its bounds.
The lighting (Shade, Ambient, Diffuse, Specular, Specular Power) is where
ParaView's Volume of image data has it: the same names, labels, panel groups
("Volume Rendering", "Lighting"), domains and defaults, read from ParaView's
own XML; the coefficients are the Surface representation's, shared.

Labels are ParaView's, made from the property names; they are also the
Python names (display.RepetitionCount), so they are not renamed.

    pvpython TestPropertyPanel.py --plugin StochasticTetra.so
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sptpvtest as t  # noqa: E402

from paraview import servermanager  # noqa: E402

# name: label, domain, default, panel visibility, what the documentation says
SETTINGS = [
    ("RepetitionCount", "Repetition Count", ("range", 1, 65536), 32, "default",
     ["default 32", "1 to 65536", "1/sqrt(LR)"]),
    ("DepthMode", "Depth Mode", ("enum", ["Sampled", "Front", "Middle", "Back"]), 0, "default",
     ["Sampled (the default)", "overlap"]),
    ("Estimator", "Estimator",
     ("enum", ["Plain", "Stratified", "Coverage", "Stratified Coverage", "Track Length"]), 4, "default",
     ["Track Length (the default)", "Plain"]),
    ("Seed", "Seed", ("range", 0, None), 0, "default", ["default 0", "0 or more"]),
    ("ProgressiveRefinement", "Progressive Refinement", ("bool",), 1, "default",
     ["On (the default)", "Maximum Repetition Count"]),
    ("MaximumRepetitionCount", "Maximum Repetition Count", ("range", 1, 1 << 20), 1024, "advanced",
     ["default 1024", "1 to 1048576"]),
    ("AccumulatedRepetitionCount", "Accumulated Repetition Count", ("information",), None,
     "advanced", ["Read-only"]),
    ("NumberOfDrawnCells", "Number Of Drawn Cells", ("information",), None, "advanced",
     ["Read-only"]),
    ("ParallelCompositing", "Parallel Compositing",
     ("enum", ["Ordered", "Depth, per repetition", "Depth, all repetitions at once"]), 0,
     "advanced", ["Ordered (the default)", "any decomposition"]),
    ("CompositedBytes", "Composited Bytes", ("information",), None, "advanced",
     ["Read-only", "0 when serial"]),
    ("TranslucentSurfaces", "Translucent Surfaces", ("bool",), 1, "default",
     ["On (the default)", "Opacity below 1"]),
    ("NumberOfTranslucentSurfaces", "Number Of Translucent Surfaces", ("information",), None,
     "advanced", ["Read-only"]),
]


def domain_of(prop):
    """The property's domain as the panel uses it: ('range', min, max),
    ('enum', [texts]) with values 0, 1, ..., ('bool',), or ('information',)."""
    if prop.GetInformationOnly():
        return ("information",)
    iterator = prop.NewDomainIterator()
    iterator.Begin()
    found = []
    while not iterator.IsAtEnd():
        domain = iterator.GetDomain()
        kind = domain.GetClassName()
        if kind in ("vtkSMIntRangeDomain", "vtkSMDoubleRangeDomain"):
            found.append(("range", domain.GetMinimum(0) if domain.GetMinimumExists(0) else None,
                          domain.GetMaximum(0) if domain.GetMaximumExists(0) else None))
        elif kind == "vtkSMEnumerationDomain":
            entries = [domain.GetEntryText(i) for i in range(domain.GetNumberOfEntries())]
            values = [domain.GetEntryValue(i) for i in range(domain.GetNumberOfEntries())]
            found.append(("enum", entries) if values == list(range(len(entries)))
                         else ("enum with values", entries, values))
        elif kind == "vtkSMBooleanDomain":
            found.append(("bool",))
        else:
            found.append((kind,))
        iterator.Next()
    return found[0] if len(found) == 1 else tuple(found)


# The lighting: name, what our documentation says.
LIGHTING = [
    ("Shade", ["Off (the default)", "headlight", "gradient"]),
    ("Ambient", ["default 0", "0 to 1"]),
    ("Diffuse", ["default 1", "0 to 1"]),
    ("Specular", ["default 0", "0 to 1"]),
    ("SpecularPower", ["default 100", "0 to 100"]),
]


def default_of(prop):
    """A prototype's property holds its default (the double properties'
    GetDefaultValue is not wrapped)."""
    return prop.GetElement(0)


def group_of(proxy, name):
    """The label of the property group of proxy that lists name, or None."""
    for i in range(proxy.GetNumberOfPropertyGroups()):
        group = proxy.GetPropertyGroup(i)
        if name in [proxy.GetPropertyName(group.GetProperty(k)) for k in range(group.GetNumberOfProperties())]:
            return group.GetXMLLabel()
    return None


def check_lighting(manager, display):
    """The lighting as ParaView's Volume of image data shows it."""
    image = manager.GetPrototypeProxy("representations", "UniformGridRepresentation")
    image_volume = manager.GetPrototypeProxy("representations", "UniformGridVolumeRepresentation")
    ours = [manager.GetPrototypeProxy("representations", n)
            for n in ("StochasticVolumeRepresentation", "ExactVolumeRepresentation")]
    t.check(image is not None and image_volume is not None and None not in ours,
            "ParaView's image representations and both of ours exist")
    for name, words in LIGHTING:
        theirs, mine = image.GetProperty(name), display.GetProperty(name)
        t.check(theirs is not None and mine is not None and mine.GetXMLLabel() == theirs.GetXMLLabel(),
                "%s is labelled as in ParaView's Volume (%r; got %r)"
                % (name, theirs and theirs.GetXMLLabel(), mine and mine.GetXMLLabel()))
        wanted_group = group_of(image, name)
        t.check(wanted_group is not None and group_of(display, name) == wanted_group,
                "%s is in the group %r, as in ParaView's Volume (got %r)"
                % (name, wanted_group, group_of(display, name)))
        reference = image_volume.GetProperty(name)
        for sub in ours:
            prop = sub.GetProperty(name)
            t.check(prop is not None and domain_of(prop) == domain_of(reference)
                    and default_of(prop) == default_of(reference),
                    "%s of %s: the domain %s and default %s of ParaView's (got %s, %s)"
                    % (name, sub.GetXMLName(), domain_of(reference), default_of(reference),
                       prop and domain_of(prop), prop and default_of(prop)))
            documentation = prop.GetDocumentation()
            text = re.sub(r"\s+", " ", documentation.GetDescription() if documentation else "").strip()
            missing = [w for w in words if w not in text]
            t.check(text.endswith(".") and not missing,
                    "%s of %s: the documentation says %s (missing %s)"
                    % (name, sub.GetXMLName(), words, missing))
    t.check(display.GetProperty("Shade").GetPanelVisibility() == "default",
            "Shade is shown by default for these representations")


def main():
    args = t.parse_args(__doc__)
    t.load_plugin(args.plugin)
    manager = servermanager.ProxyManager()
    display = manager.GetPrototypeProxy("representations", "UnstructuredGridRepresentation")
    mapper = manager.GetPrototypeProxy("mappers", "StochasticTetrahedraMapper")
    t.check(display is not None and mapper is not None, "the representation and mapper proxies exist")

    group = None
    for i in range(display.GetNumberOfPropertyGroups()):
        if display.GetPropertyGroup(i).GetXMLLabel() == "Stochastic Tetrahedra":
            group = display.GetPropertyGroup(i)
    t.check(group is not None, "the representation has a 'Stochastic Tetrahedra' group")
    names = [display.GetPropertyName(group.GetProperty(i)) for i in range(group.GetNumberOfProperties())]
    t.check(names == [s[0] for s in SETTINGS], "the group lists the settings in order (got %s)" % names)

    for name, label, domain, default, visibility, words in SETTINGS:
        prop = display.GetProperty(name)
        t.check(prop is not None and prop.GetXMLLabel() == label,
                "%s is labelled %r (got %r)" % (name, label, prop and prop.GetXMLLabel()))
        got = domain_of(prop)
        t.check(got == domain, "%s has the domain %s (got %s)" % (name, domain, got))
        # (The <ExposedProperties> entry's panel_visibility, where it has one.)
        shown = prop.GetPanelVisibility()
        t.check(shown == visibility, "%s is shown as %s (got %s)" % (name, visibility, shown))
        if default is not None:
            # (The mapper's default, or the representation's for its own settings.)
            owner = mapper.GetProperty(name) or prop
            value = owner.GetDefaultValue(0)
            t.check(value == default, "%s defaults to %s (got %s)" % (name, default, value))
        documentation = prop.GetDocumentation()
        text = re.sub(r"\s+", " ", documentation.GetDescription() if documentation else "").strip()
        missing = [w for w in words if w not in text]
        t.check(len(text) > 40 and text.endswith(".") and not missing,
                "%s's documentation is sentences saying %s (missing %s): %r"
                % (name, words, missing, text))
    check_lighting(manager, display)
    print("TestPropertyPanel: all checks passed")


if __name__ == "__main__":
    main()
