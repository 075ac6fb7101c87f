# deal.II FEM reference: filled in by the FEM-reference work.
