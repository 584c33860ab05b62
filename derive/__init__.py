"""snmotion.derive: SymPy derivation of Svensson & Naeve (1987), equation by equation.

Not built yet (issue 3); the package exists so that the layout of issue 2 is in place.
"""
