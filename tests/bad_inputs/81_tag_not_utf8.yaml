!bsep:“  - {paramenp:d{e
,39, 