# Table of contents — https://jupyterbook.org/customize/toc.html
format: jb-book
root: book/intro
parts:
  - caption: The course
    numbered: true # "1. The phenomenon"; figures "Fig. 1.2", exercises "Exercise 1.2"
    chapters:
      - file: book/01_phenomenon
        sections:
          - file: book/exercises/01_lissajous_and_energy
      - file: book/02_lagrangian
        sections:
          - file: book/exercises/02_equations_of_motion
      - file: book/03_reduction
        sections:
          - file: book/exercises/03_rod_and_modes
      - file: book/04_numerics
        sections:
          - file: book/exercises/04_your_integrator
      - file: book/05_multiscale
        sections:
          - file: book/exercises/05_modulation_period
      - file: book/06_parameter_studies
        sections:
          - file: book/exercises/06_sweeps
      - file: book/07_beyond
        sections:
          - file: book/07b_one_order_further # 7.1: a section of chapter 7, so chapter 8 stays 8
          - file: book/exercises/07_your_apparatus
      - file: book/08_your_pendulum
        sections:
          - file: book/08b_phone_video # 8.1: from a phone's video to kappa, without Tracker
          - file: book/exercises/08_your_record
  - caption: Interactive
    chapters:
      - file: book/explore
  - caption: Reference
    chapters:
      - file: book/notation
      - file: book/instructors
      - file: book/errata
      - file: book/status
      - file: book/references
