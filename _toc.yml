# Table of contents — https://jupyterbook.org/customize/toc.html
format: jb-book
root: book/intro
parts:
  - caption: The course
    numbered: true # "1. The phenomenon"; figures "Fig. 1.2", exercises "Exercise 1.2"
    chapters:
      - file: book/01_phenomenon
      - file: book/02_lagrangian
      - file: book/03_reduction
      - file: book/04_numerics
      - file: book/05_multiscale
      - file: book/06_parameter_studies
      - file: book/07_beyond
      - file: book/08_your_pendulum
  - caption: Interactive
    chapters:
      - file: book/explore
  - caption: Reference
    chapters:
      - file: book/notation
      - file: book/errata
      - file: book/status
      - file: book/references
