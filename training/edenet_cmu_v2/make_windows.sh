#!/bin/bash
# The training windows of edenet_cmu_v2 (the grounded v2 recipe on the cmu sensor): cmu_v1
# training worlds 2001-2005 simulated, each run exported as driven into world_<seed>/ and
# driven back into world_<seed>_rev/ (training/edenet_grounded_v2/export_windows.sh), under
# /tmp/c2 as command.txt expects. About 15 min and 0.7 GB. From the repository root, after make build.
set -e
build/devel/env.sh /usr/bin/python3 scripts/generate_suite.py config/suites/cmu_v1.yaml --cache /tmp/c2/suites \
  --sets train --worlds 2001,2002,2003,2004,2005
training/edenet_grounded_v2/export_windows.sh /tmp/c2/suites/cmu_v1/train /tmp/c2 2001 2002 2003 2004 2005
