# Citations of documents, sections and files in the tree resolve (docs/, README files,
# sources, help texts, experiment descriptions).
polywear_test(test_references LABELS unit SOURCES test_references.cpp)
