"""The frames a layer's last solve flags, for the panel: where an instance acts
strongly away from its own pose, and where exact weights leave [0, 1]. The
library finds them (Rig.diagnostics); this only lists them, one line each,
"frame<TAB>text", the frame first so the panel can offer a null there."""


def flagged_frames(rig, layer_index, diagnostics, samples):
    lines = []
    for item in diagnostics.get("recurrences", ()):
        lines.append(f"{item['frame']}\t{item['instance']} acts at frame {item['frame']} "
                     f"(weight {item['weight']:.2f}), far from its own frame {item['instance_frame']}")
    for item in diagnostics.get("overshoots", ()):
        lines.append(f"{item['frame']}\texact weights leave [0, 1] at frame {item['frame']} "
                     f"({item['weight']:.2f})")
    return "\n".join(lines)


def parse(text):
    """[(frame, text)] of a layer's flagged_frames."""
    out = []
    for line in text.splitlines():
        frame, _, message = line.partition("\t")
        out.append((int(frame), message))
    return out
