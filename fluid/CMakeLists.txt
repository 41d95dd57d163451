# The fluid executable arrives with the fluid solver (issue 4).
