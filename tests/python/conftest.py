import os
import sys

# The toolkit lives in scripts/lpvlab; tests import it without installing it.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
