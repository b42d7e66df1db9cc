# How Snakemake schedules this workflow's jobs locally: a workaround for its job rate limiter.
# Included by the Snakefile, and by benchmarks/scheduler_rounds.py --lift (it needs nothing else).


def lift_local_job_rate_limit(workflow):
    """Start local jobs without Snakemake's job rate limiter (``--max-jobs-per-timespan``) when
    it is at its default (100 jobs per second), which a run on one machine never reaches.

    While the limiter is set, Snakemake 9.27 arms a timer at every scheduling round that runs the
    scheduler again one timespan later; each of those rounds arms the next, and every finished
    job starts one more such chain, so the rounds per second grow with the jobs finished, each
    round going over every ready job. On the evidence (thousands of ILC jobs ready at once) the
    main Snakemake process then takes a whole CPU (docs/performance.md, "Snakemake's own work").
    Cluster runs keep the limiter (it spaces their submissions), and so do the Snakemake runs
    inside cluster jobs (they run no hooks); an explicit ``--max-jobs-per-timespan 100/1s`` is
    the default and is lifted too. If this Snakemake lacks the attributes it sets, it says so
    and leaves the limiter. (A workflow has one ``onstart:`` handler: this is it.)"""
    if not workflow.local_exec:
        return
    try:
        scheduler = workflow.scheduler
        limit = workflow.scheduling_settings.max_jobs_per_timespan
        default = limit is not None and (limit.max_jobs, limit.timespan) == (100, 1)
        limited = scheduler.job_rate_limiter is not None
    except AttributeError as exc:
        from snakemake.logging import logger

        logger.warning(
            f"workflow/rules/scheduling.smk: this Snakemake has no {exc.name!r}; its job rate "
            'limiter stays on (docs/performance.md, "Snakemake\'s own work")'
        )
        return
    if default and limited:
        scheduler.job_rate_limiter = None


onstart:
    lift_local_job_rate_limit(workflow)
