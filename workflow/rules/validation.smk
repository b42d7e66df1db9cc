# The config (config/config.yaml, then config/evidence.yaml) validated against its schema before
# any job, the machines built, and the names every rule file uses. The rule files' shared code,
# by concern: this file, roots.smk (the study roots), code.smk (the solvers and the library code
# a job depends on, and its priority), inputs.smk (the input functions of a pair's files),
# studies.smk (the hot-start studies and their methods), outputs.smk (what `all` and the
# evidence produce, and the local rules).

import copy
import functools
import hashlib
import json
import os
import re
import shlex
import sys
import types
from pathlib import Path

from snakemake.settings.types import DeploymentMethod
from snakemake.utils import validate

sys.path.insert(0, str(Path(workflow.basedir) / "workflow" / "scripts"))

from hotstart.base.closure import module_closure, module_path  # noqa: E402
from hotstart.learning.identify import fit_structures, rounding_std  # noqa: E402
from hotstart.learning.virtual import virtual_root_config  # noqa: E402
from hotstart.learning.simulator import (  # noqa: E402
    burner_method,
    method_fidelity,
    priors,
    rollout_structures,
    with_prior,
)
from hotstart.study.config import ConfigError, build_systems, check_config  # noqa: E402
from hotstart.study.config import validate as validate_config  # noqa: E402
from hotstart.study.difficulty import setting_config  # noqa: E402
from hotstart.study.fleet import fleet_document, is_generated  # noqa: E402
from hotstart.study.noise import with_fleet_noise  # noqa: E402
from hotstart.study.pairs import (  # noqa: E402
    example_task_number,
    pair_config,
    plant_structure,
    system_ids,
    task_numbers,
)
from hotstart.study.split import split_document  # noqa: E402
from hotstart.study.twin import LAST_ITERATION_METHODS  # noqa: E402

validate(config, schema="../schemas/config.schema.yaml")
RAW_CONFIG = copy.deepcopy(config)  # as written: the difficulty settings start from its machines
# A generated fleet replaces the hand-written systems; either is then set to the fleet's
# mismatch and variation (fleet/mismatch, fleet/variation), and validated as if written.
build_systems(config)
if config["systems"] != RAW_CONFIG["systems"]:
    validate(config, schema="../schemas/config.schema.yaml")
check_config(config)
PAPER_FLEET = not is_generated(config)  # the paper's values stand beside its own machines only

SYSTEMS = system_ids(config)
TASKS = [f"{k:02d}" for k in task_numbers(config)]
EXAMPLE_SYSTEM = int(config["example_system"])
EXAMPLE_TASK = f"{example_task_number(config):02d}"
# Relative to the working directory: absolute input paths would make a moved or copied study
# rerun every job ("Set of input files has changed").
SCRIPTS = Path(os.path.relpath(Path(workflow.basedir) / "workflow" / "scripts"))
LIBRARY = SCRIPTS / "hotstart"
STUDY_ENV = "../envs/study.yaml"
SPLIT = split_document(config)  # a pure function of the config: every job is planned up front
EVIDENCE = config["evidence"]
