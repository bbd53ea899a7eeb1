format: jb-book
root: book/intro
parts:
  - caption: Chapter 13
    chapters:
      - file: book/13_2_equations_of_motion
      - file: book/13_3_thrust_equation
      - file: book/13_4_rocket_performance
      - file: book/13_5_restricted_staging
      - file: book/13_6_optimal_staging
  - caption: Reference
    chapters:
      - file: book/api
      - file: book/execution_status
