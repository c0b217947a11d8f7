"""The end-of-run summary of ``playpen run``: the accepted laws, the push demos, the
stage times and where the report is, as tables on the terminal."""

from __future__ import annotations

from playpen.records import read_evaluation, read_push
from playpen.run_laws import no_pose_reason
from playpen.rundir import RunDir

__all__ = ["print_summary"]


def print_summary(folder: RunDir, times: dict[str, float]) -> None:
    """The closing table of `playpen run`: laws, pushes, stage times, where things are."""
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    evaluation = read_evaluation(folder)
    laws = Table(title="accepted laws", show_edge=False)
    for column in ("law", "F [interval]", "applicability", "runs"):
        laws.add_column(column)
    for law_id, figures in evaluation.items():
        if figures.accepted:
            marks = " (refined)" if figures.refined is not None else ""
            marks += " (marginal)" if figures.marginal else ""
            f = figures.f_interval
            laws.add_row(
                escape(law_id + marks),
                f"{f.estimate:.2f} [{f.low:.2f}, {f.high:.2f}]",
                f"{figures.applicability:.2f}",
                str(figures.counts.runs),
            )
    pushes = Table(title="push demos", show_edge=False)
    for column in ("object", "reached", "error m", "sim s", "replans", "demo"):
        pushes.add_column(column)
    for path in (folder.file(name) for name in folder.demos()):
        data = read_push(folder, path.name)
        pushes.add_row(
            data["object"],
            "yes" if data["success"] else "no",
            f"{data['final_error']:.3f}",
            f"{data['sim_seconds']:.0f}",
            str(data["replans"]),
            escape(str(path.with_suffix(".gif"))),
        )
    console = Console(highlight=False, soft_wrap=True)
    console.print(laws)
    if pushes.row_count:
        console.print(pushes)
    else:
        reason = no_pose_reason(folder)
        console.print(
            "push demos: none" + (f": {escape(reason)}" if reason else " (see the note above)")
        )
    console.print(
        "stage times: "
        + (", ".join(f"{k} {v:.0f} s" for k, v in times.items()) or "every stage up to date")
        + f"; total {sum(times.values()):.0f} s"
    )
    console.print(
        f"report: {escape(str(folder.file(RunDir.REPORT_HTML)))} "
        f"(and {escape(str(folder.file(RunDir.REPORT)))})"
    )
