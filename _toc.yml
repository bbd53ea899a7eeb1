format: jb-book
root: book/intro
parts:
  - caption: Chapter 13
    chapters:
      - file: book/13_2_equations_of_motion
      - file: book/13_3_thrust_equation
      - file: book/13_4_rocket_performance
        sections:
          - file: book/13_4b_gravity_turn
      - file: book/13_5_restricted_staging
      - file: book/13_6_optimal_staging
      - file: book/summary
  - caption: Beyond the chapter
    chapters:
      - file: book/to_orbit
  - caption: Exercises
    chapters:
      - file: book/exercises_13_2
      - file: book/exercises_13_3
      - file: book/exercises_13_4
      - file: book/exercises_13_5
      - file: book/exercises_13_6
  - caption: Reference
    chapters:
      - file: book/api
        sections:
          - file: book/api/trajectory
          - file: book/api/thrust
          - file: book/api/performance
          - file: book/api/staging
          - file: book/api/orbit
          - file: book/api/atmosphere
          - file: book/api/examples
          - file: book/api/figures
          - file: book/api/widgets
          - file: book/api/exercises
          - file: book/api/book
      - file: book/printed_digits
      - file: book/execution_status
      - file: book/notices
