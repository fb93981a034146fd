"""The ParaView panel's domains and defaults (ParaView/Views/StochasticTetra.xml)
are the mapper's: every IntRangeDomain is the range vtkSetClampMacro clamps
to, every enumeration lists the mapper's names in order (GetDepthModeName,
GetEstimatorName, capitalized), every default_values is the mapper's default,
and every property has a documentation. (The plugin's own test,
ParaView.PropertyPanel.pvpython, reads what ParaView makes of the same XML.)

    TestParaViewDomains.py StochasticTetra.xml
"""
import re
import sys
import xml.etree.ElementTree as ElementTree

import vtkspt

tree = ElementTree.parse(sys.argv[1])
proxy = tree.find(".//ProxyGroup[@name='mappers']/Proxy[@name='StochasticTetrahedraMapper']")
mapper = vtkspt.vtkStochasticTetrahedraMapper()
Mapper = vtkspt.vtkStochasticTetrahedraMapper
failures = []


def check(ok, what):
    print(("ok: " if ok else "ERROR: expected ") + what)
    if not ok:
        failures.append(what)


def title(name):
    """'stratified-coverage' -> 'Stratified Coverage', as the panel shows it."""
    return " ".join(word.capitalize() for word in name.split("-"))


ENUMERATIONS = {
    "DepthMode": [title(Mapper.GetDepthModeName(m)) for m in range(Mapper.Sampled, Mapper.Back + 1)],
    "Estimator": [title(Mapper.GetEstimatorName(e)) for e in range(Mapper.NumberOfEstimators)],
}

check(proxy is not None, "the XML defines the StochasticTetrahedraMapper proxy")
settable = [p for p in proxy if p.get("command", "").startswith("Set")]
check(len(settable) >= 6, "at least six settings (got %d)" % len(settable))
for prop in proxy:
    name = prop.get("name")
    if name is None:
        continue
    documentation = prop.find("Documentation")
    text = re.sub(r"\s+", " ", documentation.text if documentation is not None else "").strip()
    check(len(text) > 30, "%s has a documentation (got %r)" % (name, text))
    command = prop.get("command", "")
    if not command.startswith("Set"):
        continue
    getter = getattr(mapper, "Get" + command[3:])
    default = int(prop.get("default_values"))
    check(default == int(getter()), "%s defaults to the mapper's %s (XML %d)"
          % (name, getter(), default))
    bounds = prop.find("IntRangeDomain")
    if bounds is not None:
        low = getattr(mapper, "Get%sMinValue" % command[3:], None)
        high = getattr(mapper, "Get%sMaxValue" % command[3:], None)
        if low is not None:  # vtkSetClampMacro
            check(int(bounds.get("min")) == low() and int(bounds.get("max")) == high(),
                  "%s's range [%s, %s] is the mapper's clamp [%d, %d]"
                  % (name, bounds.get("min"), bounds.get("max"), low(), high()))
        else:  # an unclamped setting (Seed, unsigned): the range must hold its default
            check(int(bounds.get("min")) >= 0 and bounds.get("max") is None,
                  "%s's range starts at 0 or more, unbounded above (unsigned in the mapper)" % name)
    entries = prop.find("EnumerationDomain")
    if entries is not None:
        texts = [e.get("text") for e in entries]
        values = [int(e.get("value")) for e in entries]
        check(texts == ENUMERATIONS.get(name) and values == list(range(len(texts))),
              "%s's entries %s are the mapper's names %s, valued 0, 1, ..."
              % (name, texts, ENUMERATIONS.get(name)))
sys.exit(1 if failures else 0)
