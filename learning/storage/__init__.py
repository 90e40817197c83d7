"""Files: learned tasks saved and loaded (:mod:`~learning.storage.persistence`), as the JSON
of :mod:`~learning.storage.codec` checked by :mod:`~learning.storage.schema`, written atomically
(:mod:`~learning.storage.atomic`), read within bounds (:mod:`~learning.storage.bounds`). ``leo``
writes its outputs and reads its files through the last two as well."""
