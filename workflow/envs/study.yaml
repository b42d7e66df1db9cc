# Conda environment of every rule; mirrors environment.txt (pip is the reference install).
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python =3.11
  - pip
  - pip:
      - snakemake==9.27.1
      - snakemake-executor-plugin-slurm==2.8.0
      - snakemake-executor-plugin-slurm-jobstep==0.6.1
      - snakemake-executor-plugin-cluster-generic==1.0.9
      - casadi==3.8.2
      - numpy==2.4.6
      - scipy==1.17.1
      - scikit-learn==1.9.1
      - pandas==3.1.2
      - matplotlib==3.11.2
      - joblib==1.6.0
      - torch==2.13.0
      - jsonschema==4.26.0
      - pyyaml==6.0.3
