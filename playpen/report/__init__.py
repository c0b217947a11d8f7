"""What a run shows its reader: the report, its figures, the push demos' animations,
the web page, the paper's findings checked against the run, and the
end-of-run summary.

``sections`` (the report's Markdown, section by section), ``write``
(``report.md``, ``report.html``, the dependency graph, the plots),
``figures``, ``animation``, ``webpage``, ``findings``, ``summary``.

May import the stages (to read a trace as the learner does) and the base
modules; never the pipeline or the command line.
"""
