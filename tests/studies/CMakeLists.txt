# Smoke runs of the paper studies (postprocess/paper_studies.py --smoke): every study of the
# seed paper (Figs 5-19) on tiny settings, for both gearbox cases. The script exits non-zero if
# a hygear run fails, a figure is missing or a digest value in results.json is not finite.
# Needs Debian's python3 with numpy + matplotlib. Label: study (ctest -L study).
add_test(NAME studies/smoke
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postprocess/paper_studies.py --smoke
                 --case ${PROJECT_SOURCE_DIR}/cases/wtg-1.5mw
                 --hygear $<TARGET_FILE:hygear>
                 --out ${PROJECT_BINARY_DIR}/studies-smoke/out
                 --figures ${PROJECT_BINARY_DIR}/studies-smoke/figures)
set_tests_properties(studies/smoke PROPERTIES LABELS study TIMEOUT 600)

add_test(NAME studies/smoke-grc-750kw
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postprocess/paper_studies.py --smoke
                 --case ${PROJECT_SOURCE_DIR}/cases/grc-750kw
                 --hygear $<TARGET_FILE:hygear>
                 --out ${PROJECT_BINARY_DIR}/studies-smoke-grc-750kw/out
                 --figures ${PROJECT_BINARY_DIR}/studies-smoke-grc-750kw/figures)
set_tests_properties(studies/smoke-grc-750kw PROPERTIES LABELS study TIMEOUT 600)

# The drivetrain study (issue 11: HSS angle and speed with FE shafts, housing, gravity), reduced.
add_test(NAME studies/smoke-drivetrain
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postprocess/drivetrain_study.py --smoke
                 --hygear $<TARGET_FILE:hygear>
                 --out ${PROJECT_BINARY_DIR}/studies-smoke-drivetrain/out
                 --figures ${PROJECT_BINARY_DIR}/studies-smoke-drivetrain/figures)
set_tests_properties(studies/smoke-drivetrain PROPERTIES LABELS study TIMEOUT 600)

# The Campbell diagram and the spectra (postprocess/plot_campbell.py, spectra.py; doc/campbell.md)
# on cases/wtg-1.5mw: PNG only, a 0.5 s transient. Fast (~5 s); label study like the others, so
# they run in CI's release pass (which runs every label) and not in its sanitizer pass (Python
# over paths the C++ tests already cover). The scripts exit non-zero if a hygear run fails, a figure, CSV or digest is missing,
# the spectrum's amplitude self-test fails (--self-test) or a planet mesh's largest DTE peak is
# at no mesh order (--check-peaks).
add_test(NAME studies/campbell
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postprocess/plot_campbell.py --smoke
                 ${PROJECT_SOURCE_DIR}/cases/wtg-1.5mw
                 --hygear $<TARGET_FILE:hygear>
                 -o ${PROJECT_BINARY_DIR}/studies-campbell/campbell
                 --dlf-digest ${PROJECT_SOURCE_DIR}/doc/figures/results/drivetrain/results.json)
set_tests_properties(studies/campbell PROPERTIES LABELS study TIMEOUT 60)

add_test(NAME studies/spectra
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postprocess/spectra.py --smoke --self-test
                 --check-peaks --case ${PROJECT_SOURCE_DIR}/cases/wtg-1.5mw
                 --hygear $<TARGET_FILE:hygear> --duration 0.5 --skip 0.1
                 -o ${PROJECT_BINARY_DIR}/studies-campbell/spectra)
set_tests_properties(studies/spectra PROPERTIES LABELS study TIMEOUT 60)

# The interference diagram (postprocess/plot_interference.py, doc/campbell.md "Interference
# diagram") of cases/wtg-1.5mw on its FE ring, PNG only (~2 s); --check fails unless every
# excitation line's nodal diameters follow l z +- n = 0 (mod N) with z_s and z_r, every row's
# flags and separations and the coincidences recompute from the tables, and the rule's
# hand-worked cases (N = 3, 4, 5) hold. Label study (release pass only).
add_test(NAME studies/interference
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postprocess/plot_interference.py --smoke --check
                 ${PROJECT_SOURCE_DIR}/cases/wtg-1.5mw --set model.ring=fe --log --fmax 5000
                 --hygear $<TARGET_FILE:hygear>
                 -o ${PROJECT_BINARY_DIR}/studies-campbell/interference)
set_tests_properties(studies/interference PROPERTIES LABELS study TIMEOUT 60)

# The run-up waterfall (postprocess/waterfall.py, doc/campbell.md "Run-up waterfall"): a short
# run-up of cases/wtg-1.5mw (15.8 -> 17 rpm in 3.2 s, PNG only, ~4 s) and its Campbell diagram;
# --check fails unless the h1-h2 DTE's h1-h2 x1 order peaks within 2 % of its crossing with the
# 127.9 Hz mode (16.37 rpm). Label study (release pass only).
add_test(NAME studies/waterfall
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postprocess/waterfall.py --smoke --check
                 --case ${PROJECT_SOURCE_DIR}/cases/wtg-1.5mw
                 --hygear $<TARGET_FILE:hygear>
                 -o ${PROJECT_BINARY_DIR}/studies-campbell/waterfall)
set_tests_properties(studies/waterfall PROPERTIES LABELS study TIMEOUT 60)

# The load-sharing statistics (postprocess/load_sharing_study.py, doc/results.md "Which
# statistic"), smoke: static + a 0.12 s transient per case (wtg-1.5mw, grc-750kw), ~2 s; fails if
# a run fails, the recomputed statistics disagree with summary.json, a figure is missing or a
# value is not finite. No label.
add_test(NAME studies/load-sharing
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postprocess/load_sharing_study.py --smoke
                 --hygear $<TARGET_FILE:hygear>
                 --out ${PROJECT_BINARY_DIR}/studies-load-sharing/out
                 --figures ${PROJECT_BINARY_DIR}/studies-load-sharing/figures)
set_tests_properties(studies/load-sharing PROPERTIES LABELS study TIMEOUT 60)
