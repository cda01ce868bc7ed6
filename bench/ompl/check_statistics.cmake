# Writes .log files with heptaplan_vs_ompl, loads them with ompl_benchmark_statistics and
# checks the database has every run of every planner, with our columns.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${VS} --runs 2 --scene ${SCENE} --log-dir ${OUT} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "heptaplan_vs_ompl exited ${rc}")
endif()
execute_process(COMMAND ${PYTHON} ${STATS} ${OUT}/free_space.log -d ${OUT}/runs.db RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ompl_benchmark_statistics exited ${rc}")
endif()
execute_process(COMMAND ${PYTHON} -c [=[
import sqlite3, sys
c = sqlite3.connect(sys.argv[1])
rows = c.execute('SELECT p.name, COUNT(*), SUM(r.solved), SUM(r.certified_collision_free), '
                 'COUNT(r.duration), COUNT(r.peak_jerk_ratio) FROM runs r '
                 'JOIN plannerConfigs p ON p.id = r.plannerid GROUP BY p.name ORDER BY p.name').fetchall()
expected = [('geometric_RRTConnect+simplifyMax+smooth7', 2, 2, 2, 2, 2),
            ('geometric_RRTConnect+simplifyMax+trapezoid', 2, 2, 2, 2, 0),  # inf jerk -> NULL
            ('heptaplan', 2, 2, 2, 2, 2)]
assert rows == expected, rows
assert c.execute('SELECT runcount, version FROM experiments').fetchall() == [(2, 'heptaplan 0.1.0')]
assert c.execute("SELECT description FROM enums WHERE name = 'status' AND value = 6").fetchone() == ('Exact solution',)
print('ompl_benchmark_statistics read', sum(r[1] for r in rows), 'runs')
]=] ${OUT}/runs.db RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the database from ompl_benchmark_statistics is not as expected")
endif()
