"""The paper's model, derived again from first principles (numpy and scipy only).

The paper: "Theoretical model for the pulse dynamics in a long granular chain" (a 1-D chain of
equal masses with one-sided linear contacts, hit at one end).  Its continuum equation (Eq. 19)
is Hinch and Saint-Jean's: E. J. Hinch and S. Saint-Jean, "The fragmentation of a line of balls
by an impact", Proc. R. Soc. Lond. A 455, 3201 (1999), whose printed values the registry keeps
as ``hsj``.  ``similarity`` is the project's own long-time theory, kept apart from the paper's.
"""
