"""Reading a pbxshock deck (deck_defaulted.xml in every output directory) and the files of a
run directory, for the plotting scripts."""
import glob
import os
import xml.etree.ElementTree as ET


def read_deck(path):
    """Returns a function get("Sublist/Sub/name") -> value (float, int, bool or str)."""
    root = ET.parse(path).getroot()

    def get(key):
        node = root
        *lists, name = key.split("/")
        for part in lists:
            node = next(c for c in node.findall("ParameterList") if c.get("name") == part)
        p = next(c for c in node.findall("Parameter") if c.get("name") == name)
        t, v = p.get("type"), p.get("value")
        if t == "double":
            return float(v)
        if t == "int":
            return int(v)
        if t == "bool":
            return v.lower() == "true"
        return v
    return get


def last_fields(run_dir):
    """The last fields_NNNNNN.h5 of a run directory."""
    files = sorted(glob.glob(os.path.join(run_dir, "fields_*.h5")))
    if not files:
        raise SystemExit(f"no fields_*.h5 in {run_dir}: run the deck first")
    return files[-1]


def save_figure(fig, output, run_dir, default_name, tool):
    """Writes fig to output (or run_dir/default_name) and says where."""
    out = output or os.path.join(run_dir, default_name)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"{tool}: wrote {out}")
