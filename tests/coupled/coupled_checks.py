"""The coupled checks' report: each (name, value, ok) on a line, then the run's interface
iterations and wall time; the exit status is 1 when any check failed."""


def report(checks, summary, width):
    failed = 0
    for name, value, ok in checks:
        print('%-*s %-24s %s' % (width, name, value, 'ok' if ok else 'FAILED'))
        failed += not ok
    c = summary['coupling']
    if 'iterations_mean' in c:  # implicit
        print('iterations a window: mean %.1f, max %d; wall %.0f s'
              % (c['iterations_mean'], c['iterations_max'], summary['wall_seconds']))
    else:
        print('explicit: %d fluid steps for %d windows; wall %.0f s'
              % (c['fluid_steps'], c['windows'], summary['wall_seconds']))
    return 1 if failed else 0
