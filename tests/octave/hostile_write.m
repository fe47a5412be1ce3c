function hostile_write(path, text)
% HOSTILE_WRITE  Write TEXT (bytes) to PATH: the broken files of test_hostile.
  fid = fopen(path, 'w');
  fwrite(fid, text, 'uint8');
  fclose(fid);
end
