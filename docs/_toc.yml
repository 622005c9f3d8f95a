# The book's table of contents (sphinx-external-toc). The chapters are every notebook in
# notebooks/, in file-name order: a new notebooks/NN_name.py joins the book without an edit here.
root: index
subtrees:
  - caption: The study
    numbered: false
    entries:
      - glob: notebooks/*
  - caption: Reference
    entries:
      - file: paper_notes
      - file: notation
      - file: bibliography
      - file: speed
