format: jb-book
root: book/intro
parts:
  - caption: Reference
    chapters:
      - file: book/api
      - file: book/execution_status
