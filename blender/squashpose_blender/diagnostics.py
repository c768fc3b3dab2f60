"""The frames a layer's last solve flags, for the panel: where a sculpted
instance acts strongly away from its own frame (the library's recurrences),
and where exact weights leave [0, 1] (its overshoots). The library finds them
(Rig.diagnostics); this only lists them, one line each, "frame<TAB>text",
the frame (each span's peak) first so the panel can offer a null there."""


def _span_text(span):
    frames = f"{span['first']}" if span["first"] == span["last"] else f"{span['first']}–{span['last']}"
    return frames, span["peak_frame"], span["peak_weight"]


def flagged_frames(rig, layer_index, diagnostics, samples):
    lines = []
    for item in diagnostics.get("recurrences", ()):
        for span in item["spans"]:
            frames, peak, weight = _span_text(span)
            lines.append(f"{peak}\t{item['name']} (frame {item['frame']}) acts again at {frames} "
                         f"(weight {weight:.2f} at {peak})")
    for span in diagnostics.get("overshoots", ()):
        frames, peak, weight = _span_text(span)
        who = f"{span['instance']}: " if span.get("instance") else ""
        lines.append(f"{peak}\t{who}exact weights leave [0, 1] at {frames} ({weight:.2f} at {peak})")
    return "\n".join(lines)


def parse(text):
    """[(frame, text)] of a layer's flagged_frames."""
    out = []
    for line in text.splitlines():
        frame, _, message = line.partition("\t")
        out.append((int(frame), message))
    return out
